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
  for (int i = 0; i < g.dim(); ++i) a.push_back(w[static_cast<std::size_t>(i)] * g.axes[i].spacing());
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
  const std::vector<std::vector<int>> shapes = {{17, 23}, {9, 2, 13}, {6, 7, 5, 4}, {2, 31},
                                                {11, 8, 6}, {5, 3, 6, 7}};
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
  double max = 0;            // max |f - exact| over the checked nodes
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
        INFO("signed " << signed_inside << ", squared level " << squared_level
                       << ": max error " << e.max << " = " << e.max_over_bound << " bound");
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
    for (bool signed_inside : {false, true}) {
      auto f = baker::region_distance_field(g, level, w, signed_inside, 2);
      REQUIRE(f.ok());
      double worst = 0, worst_far = 0;
      for (std::uint64_t i = 0; i < n; ++i) {
        g.node(i, q.data());
        double exact = box.distance(q.data());
        if (!signed_inside) exact = std::max(0.0, exact);
        const double err = std::abs(f.value()[i] - exact) - 6e-8 * std::abs(exact);
        // The piecewise-smooth bound: delta min(1, delta / |f|).
        const double bound = delta * std::min(1.0, delta / std::max(std::abs(exact), 1e-300));
        if (err / bound > worst) {
          std::printf("worst so far: exact %g f %g err %g delta %g amax? q-c:", exact, f.value()[i], err, delta);
          for (int k = 0; k < g.dim(); ++k) std::printf(" %g/%g(a=%g)", w[k]*(q[k]-box.c[k]), w[k]*box.half[k], w[k]*g.axes[k].spacing());
          std::printf("\n");
        }
        worst = std::max(worst, err / bound);
        if (std::abs(exact) > 3 * delta) worst_far = std::max(worst_far, err / delta);
      }
      INFO("D = " << g.dim() << " signed " << signed_inside << ": worst error / bound " << worst
                  << ", far from the box (> 3 delta): worst error / delta " << worst_far);
      CHECK(worst <= 1.0);
      CHECK(worst_far <= 1.0 / 3.0);
    }
  }
}
