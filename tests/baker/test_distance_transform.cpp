// The exact weighted distance transforms: the squared transform against brute force in
// every dimension, the sub-cell region distance against analytic balls and boxes within
// the bound stated in docs/distance_transform.md, its convergence, signs, determinism and
// input errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "csef/baker/distance_transform.hpp"
#include "csef/baker/distance_transform_1d.hpp"
#include "csef/baker/distance_transform_region.hpp"
#include "csef/baker/grid_spec.hpp"

using namespace csef;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

fields::JointVector vec(const std::vector<double>& v) {
  fields::JointVector out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[i];
  return out;
}

// A grid with the given counts and random, unequal bounds (so unequal spacings).
baker::GridSpec random_grid(std::mt19937_64& rng, const std::vector<int>& counts) {
  std::uniform_real_distribution<double> lo(-2, 0), span(0.5, 3);
  std::vector<double> l, u;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    l.push_back(lo(rng));
    u.push_back(l.back() + span(rng));
  }
  auto g = baker::make_grid(vec(l), vec(u), counts);
  REQUIRE(g.ok());
  return g.value();
}

std::vector<double> random_weights(std::mt19937_64& rng, int d) {
  std::uniform_real_distribution<double> w(0.3, 3);
  std::vector<double> out;
  for (int i = 0; i < d; ++i) out.push_back(w(rng));
  return out;
}

// Node indices of node `index` (axis 0 slowest).
std::vector<int> indices(const baker::GridSpec& g, std::uint64_t index) {
  std::vector<int> out(static_cast<std::size_t>(g.dim()));
  for (int i = g.dim() - 1; i >= 0; --i) {
    const auto c = static_cast<std::uint64_t>(g.axes[i].count);
    out[static_cast<std::size_t>(i)] = static_cast<int>(index % c);
    index /= c;
  }
  return out;
}

// The definition: min over all nodes p of sum (a_i (x_i - p_i))^2 + f(p).
std::vector<double> brute_force(const baker::GridSpec& g, const std::vector<double>& f,
                                const std::vector<double>& w) {
  const std::uint64_t n = g.node_count();
  std::vector<std::vector<int>> idx;
  for (std::uint64_t i = 0; i < n; ++i) idx.push_back(indices(g, i));
  std::vector<double> a;
  for (int i = 0; i < g.dim(); ++i)
    a.push_back(w[static_cast<std::size_t>(i)] * g.axes[i].spacing());
  std::vector<double> out(n, kInf);
  for (std::uint64_t x = 0; x < n; ++x)
    for (std::uint64_t p = 0; p < n; ++p) {
      if (f[p] == kInf) continue;
      double s = f[p];
      for (int i = 0; i < g.dim(); ++i) {
        const double dx = a[static_cast<std::size_t>(i)] * (idx[x][static_cast<std::size_t>(i)] -
                                                            idx[p][static_cast<std::size_t>(i)]);
        s += dx * dx;
      }
      out[x] = std::min(out[x], s);
    }
  return out;
}

// Random f: a mask (0 on ~10 % of the nodes, inf elsewhere) or a function with values of
// both signs and ~30 % inf.
std::vector<double> random_f(std::mt19937_64& rng, std::uint64_t n, bool mask) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> f(n);
  for (auto& v : f) {
    if (mask)
      v = u(rng) < 0.1 ? 0.0 : kInf;
    else
      v = u(rng) < 0.3 ? kInf : 6.0 * u(rng) - 1.0;
  }
  return f;
}

void check_exact(const baker::GridSpec& g, const std::vector<double>& f,
                 const std::vector<double>& w) {
  auto r = baker::squared_distance_transform(g, f, w, 2);
  REQUIRE(r.ok());
  const auto expect = brute_force(g, f, w);
  for (std::size_t i = 0; i < expect.size(); ++i) {
    if (expect[i] == kInf) {
      REQUIRE(r.value()[i] == kInf);
    } else {
      INFO("node " << i);
      REQUIRE(std::abs(r.value()[i] - expect[i]) <= 1e-9 * std::max(1.0, std::abs(expect[i])));
    }
  }
}

}  // namespace

TEST_CASE("envelope_1d: equals brute force, argmin attains it, inf skipped") {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  baker::EnvelopeScratch scratch;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 40);
    const double a = 0.1 + 3 * u(rng);
    std::vector<double> f(static_cast<std::size_t>(n));
    for (auto& v : f) v = u(rng) < 0.4 ? kInf : 10 * u(rng) - 2;
    std::vector<double> d = f;
    std::vector<int> arg(static_cast<std::size_t>(n));
    baker::envelope_1d(d.data(), n, a, arg.data(), scratch);
    for (int x = 0; x < n; ++x) {
      double best = kInf;
      for (int p = 0; p < n; ++p) best = std::min(best, std::pow(a * (x - p), 2) + f[p]);
      if (best == kInf) {
        CHECK(d[x] == kInf);
        CHECK(arg[x] == -1);
      } else {
        REQUIRE(std::abs(d[x] - best) <= 1e-12 * std::max(1.0, std::abs(best)));
        REQUIRE(arg[x] >= 0);
        CHECK(std::pow(a * (x - arg[x]), 2) + f[arg[x]] == d[x]);
      }
    }
  }
}

TEST_CASE("envelope_1d_points: sub-cell vertices, duplicates, none") {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  baker::EnvelopeScratch scratch;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 30);
    const int m = static_cast<int>(rng() % 8);
    std::vector<double> pos, val;
    for (int i = 0; i < m; ++i) pos.push_back((n - 1) * u(rng));
    std::sort(pos.begin(), pos.end());
    if (m >= 2 && trial % 3 == 0) pos[1] = pos[0];  // coincident crossings
    for (int i = 0; i < m; ++i) val.push_back(u(rng) < 0.5 ? 0.0 : u(rng));
    const double a = 0.2 + u(rng);
    std::vector<double> d(static_cast<std::size_t>(n));
    std::vector<int> arg(static_cast<std::size_t>(n));
    baker::envelope_1d_points(pos.data(), val.data(), m, n, a, d.data(), arg.data(), scratch);
    for (int x = 0; x < n; ++x) {
      double best = kInf;
      for (int p = 0; p < m; ++p) best = std::min(best, std::pow(a * (x - pos[p]), 2) + val[p]);
      if (m == 0) {
        CHECK(d[x] == kInf);
        CHECK(arg[x] == -1);
      } else {
        REQUIRE(std::abs(d[x] - best) <= 1e-12 * std::max(1.0, best));
        REQUIRE(std::abs(std::pow(a * (x - pos[arg[x]]), 2) + val[arg[x]] - d[x]) <= 1e-12);
      }
    }
  }
}

TEST_CASE("squared_distance_transform: exact against brute force in D = 2, 3, 4") {
  std::mt19937_64 rng(3);
  const std::vector<std::vector<int>> shapes = {{17, 23}, {9, 2, 13}, {6, 7, 5, 4},
                                                {2, 31},  {11, 8, 6}, {5, 3, 6, 7}};
  for (const auto& counts : shapes)
    for (int trial = 0; trial < 4; ++trial) {
      const auto g = random_grid(rng, counts);
      const auto w = random_weights(rng, g.dim());
      check_exact(g, random_f(rng, g.node_count(), trial % 2 == 0), w);
    }
}

TEST_CASE("squared_distance_transform: exact in D = 1 and D = 5..7 on tiny grids") {
  std::mt19937_64 rng(4);
  const std::vector<std::vector<int>> shapes = {
      {2}, {37}, {3, 4, 2, 3, 4}, {2, 3, 3, 2, 3, 2}, {2, 3, 2, 3, 2, 3, 2}, {3, 3, 3, 3, 3, 3, 3}};
  for (const auto& counts : shapes)
    for (int trial = 0; trial < 3; ++trial) {
      const auto g = random_grid(rng, counts);
      const auto w = random_weights(rng, g.dim());
      check_exact(g, random_f(rng, g.node_count(), trial != 1), w);
    }
}

TEST_CASE("squared_distance_transform: inf handling") {
  std::mt19937_64 rng(5);
  const auto g = random_grid(rng, {5, 6, 7});
  const std::vector<double> w = {1, 2, 0.5};
  // No source anywhere: everything stays inf.
  auto none = baker::squared_distance_transform(g, std::vector<double>(g.node_count(), kInf), w, 2);
  REQUIRE(none.ok());
  for (double v : none.value()) CHECK(v == kInf);
  // One source: everything finite, zero at the source.
  std::vector<double> one(g.node_count(), kInf);
  one[77] = 0;
  auto r = baker::squared_distance_transform(g, one, w, 1);
  REQUIRE(r.ok());
  CHECK(r.value()[77] == 0);
  for (double v : r.value()) CHECK(std::isfinite(v));
  check_exact(g, one, w);
}

// ---- the region distance -----------------------------------------------------------------

namespace {

// The bound of docs/distance_transform.md for a smooth boundary of curvature radius R
// (weighted units) and a distance-like level: delta^2 / (2 R).
double cell_diagonal(const baker::GridSpec& g, const fields::JointVector& w) {
  double s = 0;
  for (int i = 0; i < g.dim(); ++i) s += std::pow(w[i] * g.axes[i].spacing(), 2);
  return std::sqrt(s);
}

struct Ball {
  fields::JointVector c, w;
  double eps;
  double r(const double* q) const {
    double s = 0;
    for (int i = 0; i < c.size(); ++i) s += std::pow(w[i] * (q[i] - c[i]), 2);
    return std::sqrt(s);
  }
};

struct Box {
  fields::JointVector c, half, w;  // centre, half widths (axis units), weights
  // max_i w_i (|q_i - c_i| - half_i): <= 0 exactly inside, piecewise linear.
  double level(const double* q) const {
    double m = -kInf;
    for (int i = 0; i < c.size(); ++i) m = std::max(m, w[i] * (std::abs(q[i] - c[i]) - half[i]));
    return m;
  }
  // The analytic signed weighted distance.
  double distance(const double* q) const {
    double out2 = 0, in = kInf;
    for (int i = 0; i < c.size(); ++i) {
      const double e = w[i] * (std::abs(q[i] - c[i]) - half[i]);
      if (e > 0) out2 += e * e;
      in = std::min(in, -e);
    }
    return out2 > 0 ? std::sqrt(out2) : -in;
  }
};

Ball random_ball(std::mt19937_64& rng, const baker::GridSpec& g, const fields::JointVector& w) {
  std::uniform_real_distribution<double> u(0.35, 0.65);
  Ball b{fields::JointVector(g.dim()), w, 0};
  double min_extent = kInf;
  for (int i = 0; i < g.dim(); ++i) {
    b.c[i] = g.axes[i].min + u(rng) * (g.axes[i].max - g.axes[i].min);
    min_extent = std::min(min_extent, w[i] * (g.axes[i].max - g.axes[i].min));
  }
  b.eps = 0.3 * min_extent;  // well inside the grid
  return b;
}

struct ErrorStats {
  double max = 0;             // max |f - exact| over the checked nodes
  double max_over_bound = 0;  // max |f - exact| / bound
};

// Region distance of the ball (level = ||W (q - c)|| - eps, or its square variant) against
// the analytic one at every node.
ErrorStats ball_errors(const baker::GridSpec& g, const Ball& b, bool signed_inside,
                       bool squared_level, int threads = 2) {
  const std::uint64_t n = g.node_count();
  std::vector<double> level(n);
  std::vector<double> q(static_cast<std::size_t>(g.dim()));
  for (std::uint64_t i = 0; i < n; ++i) {
    g.node(i, q.data());
    const double r = b.r(q.data());
    level[i] = squared_level ? r * r - b.eps * b.eps : r - b.eps;
  }
  auto f = baker::region_distance_field(g, level, b.w, signed_inside, threads);
  REQUIRE(f.ok());
  const double delta = cell_diagonal(g, b.w);
  const double bound = delta * delta / (2 * b.eps);
  ErrorStats e;
  for (std::uint64_t i = 0; i < n; ++i) {
    g.node(i, q.data());
    const double r = b.r(q.data());
    const double exact = signed_inside ? r - b.eps : std::max(0.0, r - b.eps);
    // float storage adds half an ulp of the value.
    const double err = std::abs(f.value()[i] - exact) - 6e-8 * std::abs(exact);
    e.max = std::max(e.max, err);
    e.max_over_bound = std::max(e.max_over_bound, err / bound);
  }
  return e;
}

}  // namespace

TEST_CASE("region_distance_field: weighted ball within delta^2 / (2 R) in D = 2, 3, 4") {
  std::mt19937_64 rng(6);
  const std::vector<std::vector<int>> shapes = {{121, 97}, {41, 37, 45}, {19, 23, 21, 17}};
  for (const auto& counts : shapes) {
    const auto g = random_grid(rng, counts);
    const auto wv = random_weights(rng, g.dim());
    const auto w = vec(wv);
    const Ball b = random_ball(rng, g, w);
    INFO("D = " << g.dim() << ", delta / eps = " << cell_diagonal(g, w) / b.eps);
    for (bool signed_inside : {false, true})
      for (bool squared_level : {false, true}) {
        const auto e = ball_errors(g, b, signed_inside, squared_level);
        INFO("signed " << signed_inside << ", squared level " << squared_level << ": max error "
                       << e.max << " = " << e.max_over_bound << " bound");
        CHECK(e.max_over_bound <= 1.0);
      }
  }
}

TEST_CASE("region_distance_field: axis-aligned box within its bound in D = 2, 3, 4") {
  std::mt19937_64 rng(7);
  const std::vector<std::vector<int>> shapes = {{101, 89}, {37, 41, 33}, {17, 19, 21, 18}};
  std::uniform_real_distribution<double> u(0.3, 0.7), hw(0.12, 0.3);
  for (const auto& counts : shapes) {
    const auto g = random_grid(rng, counts);
    const auto w = vec(random_weights(rng, g.dim()));
    Box box{fields::JointVector(g.dim()), fields::JointVector(g.dim()), w};
    for (int i = 0; i < g.dim(); ++i) {
      const double ext = g.axes[i].max - g.axes[i].min;
      box.c[i] = g.axes[i].min + u(rng) * ext;
      box.half[i] = hw(rng) * ext;
    }
    const std::uint64_t n = g.node_count();
    std::vector<double> level(n), q(static_cast<std::size_t>(g.dim()));
    for (std::uint64_t i = 0; i < n; ++i) {
      g.node(i, q.data());
      level[i] = box.level(q.data());
    }
    const double delta = cell_diagonal(g, w);
    double a_max = 0;
    for (int i = 0; i < g.dim(); ++i) a_max = std::max(a_max, w[i] * g.axes[i].spacing());
    for (bool signed_inside : {false, true}) {
      auto f = baker::region_distance_field(g, level, w, signed_inside, 2);
      REQUIRE(f.ok());
      double worst = 0, worst_face = 0;
      for (std::uint64_t i = 0; i < n; ++i) {
        g.node(i, q.data());
        double exact = box.distance(q.data());
        if (!signed_inside) exact = std::max(0.0, exact);
        const double err = std::abs(f.value()[i] - exact) - 6e-8 * std::abs(exact);
        // The piecewise-smooth bound: eps_c + delta min(1, delta / |f|), eps_c <= a_max.
        const double bound =
            a_max + delta * std::min(1.0, delta / std::max(std::abs(exact), 1e-300));
        worst = std::max(worst, err / bound);
        // Outside, facing one face, and 3 a_max or more (weighted) from the other faces: there
        // the boundary is flat and the level linear around the crossings, so the crossings
        // and the tangent plane are exact.
        int out_axes = 0;
        bool clear = true;
        for (int k = 0; k < g.dim(); ++k) {
          const double e = std::abs(q[k] - box.c[k]) - box.half[k];
          out_axes += e > 0;
          if (e <= 0 && w[k] * e > -3 * a_max) clear = false;
        }
        if (out_axes == 1 && clear) worst_face = std::max(worst_face, err);
      }
      INFO("D = " << g.dim() << " signed " << signed_inside << ": worst error / bound " << worst
                  << ", worst error facing a face " << worst_face);
      CHECK(worst <= 1.0);
      CHECK(worst_face <= 1e-9);
    }
  }
}

TEST_CASE("region_distance_field: second-order convergence, far below the node-snapped error") {
  // The same weighted ball on grids refined by 2: the sub-cell error falls by ~4 (the bound
  // delta^2 / (2 R) by exactly 4), while the transform of the inside nodes (the boundary
  // snapped to nodes) stays at a fraction of delta.
  const auto w = vec({1.0, 2.5});
  const Ball b{vec({0.13, -0.07}), w, 0.9};
  double previous = 0;
  for (int n : {41, 81, 161, 321}) {
    auto g = baker::make_grid(vec({-1.5, -1.0}), vec({1.5, 1.0}), {n, n});
    REQUIRE(g.ok());
    const auto e = ball_errors(g.value(), b, true, false);
    // Node-snapped: squared transform of the inside-node mask.
    std::vector<double> mask(g->node_count());
    std::vector<double> q(2);
    for (std::uint64_t i = 0; i < mask.size(); ++i) {
      g->node(i, q.data());
      mask[i] = b.r(q.data()) <= b.eps ? 0.0 : kInf;
    }
    auto snapped = baker::squared_distance_transform(g.value(), mask, {w[0], w[1]}, 2);
    REQUIRE(snapped.ok());
    double snapped_err = 0;
    for (std::uint64_t i = 0; i < mask.size(); ++i) {
      g->node(i, q.data());
      snapped_err = std::max(snapped_err, std::abs(std::sqrt(snapped.value()[i]) -
                                                   std::max(0.0, b.r(q.data()) - b.eps)));
    }
    const double delta = cell_diagonal(g.value(), w);
    INFO("n = " << n << ": sub-cell max error " << e.max << " (" << e.max_over_bound
                << " of delta^2/(2R)), node-snapped " << snapped_err << " = " << snapped_err / delta
                << " delta");
    CHECK(e.max_over_bound <= 1.0);
    CHECK(e.max <= 0.05 * snapped_err);
    if (previous > 0) CHECK(e.max <= 0.4 * previous);
    previous = e.max;
  }
}

TEST_CASE("region_distance_field: D = 1 is exact for a linear level, nodes on the boundary are 0") {
  auto g = baker::make_grid(vec({-1.0}), vec({1.0}), {21});  // node 13 is at 0.3
  REQUIRE(g.ok());
  const auto w = vec({1.7});
  for (double tau : {0.3, 0.3 + 1e-3, -0.55}) {
    std::vector<double> level(21);
    for (int i = 0; i < 21; ++i) level[i] = g->axes[0].node(i) - tau;  // Omega = q <= tau
    auto s = baker::region_distance_field(g.value(), level, w, true, 1);
    auto u = baker::region_distance_field(g.value(), level, w, false, 1);
    REQUIRE(s.ok());
    REQUIRE(u.ok());
    for (int i = 0; i < 21; ++i) {
      const double exact = 1.7 * (g->axes[0].node(i) - tau);
      CHECK(s.value()[i] == Approx(exact).margin(1e-6));
      CHECK(u.value()[i] == Approx(std::max(0.0, exact)).margin(1e-6));
      if (level[i] == 0) CHECK(s.value()[i] == 0.0f);
    }
  }
}

TEST_CASE("region_distance_field: sign conventions of the signed mode") {
  std::mt19937_64 rng(8);
  for (const auto& counts : std::vector<std::vector<int>>{{50, 60}, {20, 25, 22}}) {
    const auto g = random_grid(rng, counts);
    const auto w = vec(random_weights(rng, g.dim()));
    const Ball b = random_ball(rng, g, w);
    std::vector<double> level(g.node_count()), q(static_cast<std::size_t>(g.dim()));
    for (std::uint64_t i = 0; i < level.size(); ++i) {
      g.node(i, q.data());
      level[i] = b.r(q.data()) - b.eps;
    }
    auto s = baker::region_distance_field(g, level, w, true, 2);
    auto u = baker::region_distance_field(g, level, w, false, 2);
    REQUIRE(s.ok());
    REQUIRE(u.ok());
    std::uint64_t inside = 0;
    for (std::uint64_t i = 0; i < level.size(); ++i) {
      if (level[i] <= 0) {
        ++inside;
        REQUIRE(u.value()[i] == 0.0f);  // unsigned: zero in Omega
        REQUIRE(s.value()[i] <= 0.0f);  // signed: minus the distance to the boundary
      } else {
        REQUIRE(u.value()[i] > 0.0f);
        REQUIRE(s.value()[i] == u.value()[i]);  // outside both modes agree exactly
      }
    }
    CHECK(inside > 0);
    CHECK(inside < level.size());
  }
}

TEST_CASE("distance transforms: bit-identical for 1, 2 and all threads") {
  std::mt19937_64 rng(9);
  const auto g = random_grid(rng, {33, 41, 29});
  const auto wv = random_weights(rng, 3);
  const auto f = random_f(rng, g.node_count(), true);
  auto one = baker::squared_distance_transform(g, f, wv, 1);
  auto two = baker::squared_distance_transform(g, f, wv, 2);
  auto all = baker::squared_distance_transform(g, f, wv, 0);
  REQUIRE(one.ok());
  REQUIRE(two.ok());
  REQUIRE(all.ok());
  const std::size_t bytes = f.size() * sizeof(double);
  CHECK(std::memcmp(one->data(), two->data(), bytes) == 0);
  CHECK(std::memcmp(one->data(), all->data(), bytes) == 0);

  const auto w = vec(wv);
  const Ball b = random_ball(rng, g, w);
  std::vector<double> level(g.node_count()), q(3);
  for (std::uint64_t i = 0; i < level.size(); ++i) {
    g.node(i, q.data());
    level[i] = b.r(q.data()) - b.eps;
  }
  for (bool signed_inside : {false, true}) {
    auto r1 = baker::region_distance_field(g, level, w, signed_inside, 1);
    auto r2 = baker::region_distance_field(g, level, w, signed_inside, 2);
    REQUIRE(r1.ok());
    REQUIRE(r2.ok());
    CHECK(std::memcmp(r1->data(), r2->data(), level.size() * sizeof(float)) == 0);
  }
}

TEST_CASE("distance transforms: bad input is a one-line error") {
  auto g = baker::make_grid(vec({0, 0}), vec({1, 2}), {4, 5});
  REQUIRE(g.ok());
  const std::vector<double> f(20, 0.0);
  const auto one_line = [](const std::string& e) {
    INFO(e);
    CHECK(!e.empty());
    CHECK(e.find('\n') == std::string::npos);
  };
  const auto sq_fails = [&](const baker::GridSpec& grid, const std::vector<double>& values,
                            const std::vector<double>& w) {
    auto r = baker::squared_distance_transform(grid, values, w, 1);
    CHECK(!r.ok());
    one_line(r.error());
  };
  sq_fails(g.value(), std::vector<double>(19, 0.0), {1, 1});  // size mismatch
  sq_fails(g.value(), f, {1});                                // weight count
  sq_fails(g.value(), f, {1, 0});                             // weight 0
  sq_fails(g.value(), f, {-1, 1});                            // negative
  sq_fails(g.value(), f, {1, NAN});                           // NaN
  sq_fails(g.value(), f, {kInf, 1});                          // inf
  auto with_nan = f;
  with_nan[7] = NAN;
  sq_fails(g.value(), with_nan, {1, 1});
  auto with_minus_inf = f;
  with_minus_inf[3] = -kInf;
  sq_fails(g.value(), with_minus_inf, {1, 1});
  sq_fails(baker::GridSpec{}, {}, {});  // 0 axes
  baker::GridSpec eight;
  eight.axes.assign(8, runtime::Axis{0, 1, 2});
  sq_fails(eight, std::vector<double>(256, 0.0), std::vector<double>(8, 1.0));  // 8 axes
  baker::GridSpec bad_axis = g.value();
  bad_axis.axes[1].count = 1;
  sq_fails(bad_axis, std::vector<double>(4, 0.0), {1, 1});

  const auto rg_fails = [&](const baker::GridSpec& grid, const std::vector<double>& level,
                            const fields::JointVector& w, bool signed_inside) {
    auto r = baker::region_distance_field(grid, level, w, signed_inside, 1);
    CHECK(!r.ok());
    one_line(r.error());
  };
  std::vector<double> level(20);
  for (int i = 0; i < 20; ++i) level[i] = i - 9.5;
  rg_fails(g.value(), std::vector<double>(21, 0.0), vec({1, 1}), false);
  rg_fails(g.value(), level, vec({1, 1, 1}), false);
  rg_fails(g.value(), level, vec({1, 0}), false);
  rg_fails(g.value(), level, vec({NAN, 1}), true);
  auto level_nan = level;
  level_nan[4] = NAN;
  rg_fails(g.value(), level_nan, vec({1, 1}), false);
  auto level_inf = level;
  level_inf[5] = kInf;
  rg_fails(g.value(), level_inf, vec({1, 1}), false);
  rg_fails(g.value(), std::vector<double>(20, 1.0), vec({1, 1}), false);  // Omega misses grid
  rg_fails(g.value(), std::vector<double>(20, -1.0), vec({1, 1}), true);  // no boundary
  rg_fails(eight, std::vector<double>(256, -1.0), fields::JointVector::Ones(7), false);
  // Unsigned and every node inside: all zero, not an error.
  auto all_in =
      baker::region_distance_field(g.value(), std::vector<double>(20, -1.0), vec({1, 1}), false, 1);
  REQUIRE(all_in.ok());
  for (float v : all_in.value()) CHECK(v == 0.0f);
}
