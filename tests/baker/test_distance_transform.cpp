// The exact weighted distance transforms: the squared transform against brute force in
// every dimension; the region distance against the exhaustive distance to its sampled set,
// its Lipschitz property and the inside-node bound, against analytic balls and boxes
// within the bounds stated in docs/distance_transform.md; convergence, signs, determinism
// and input errors.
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

// delta, the weighted cell diagonal (weighted units).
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

// The sampled region S of docs/distance_transform.md, by enumeration: the inside nodes
// (level <= 0; with `inside_side` false the outside nodes instead, the S' of the signed
// mode) and the crossing of every edge between an inside and an outside node, where the
// linear interpolant of the level is 0. Points in weighted coordinates, D per point.
std::vector<double> sampled_set(const baker::GridSpec& g, const std::vector<double>& level,
                                const fields::JointVector& w, bool inside_side) {
  const int d = g.dim();
  std::vector<double> pts, q(static_cast<std::size_t>(d));
  for (std::uint64_t i = 0; i < level.size(); ++i) {
    const auto ix = indices(g, i);
    g.node(i, q.data());
    if ((level[i] <= 0) == inside_side)
      for (int k = 0; k < d; ++k) pts.push_back(w[k] * q[k]);
    std::uint64_t stride = 1;
    for (int k = d - 1; k >= 0; --k) {
      if (ix[static_cast<std::size_t>(k)] + 1 < g.axes[k].count) {
        const double l0 = level[i], l1 = level[i + stride];
        if ((l0 <= 0) != (l1 <= 0)) {
          const double t = l0 / (l0 - l1);
          for (int j = 0; j < d; ++j)
            pts.push_back(w[j] * (q[j] + (j == k ? t * g.axes[k].spacing() : 0.0)));
        }
      }
      stride *= static_cast<std::uint64_t>(g.axes[k].count);
    }
  }
  return pts;
}

// Exhaustive search: weighted distance from node x to the nearest point of pts.
double nearest_point(const baker::GridSpec& g, std::uint64_t x, const fields::JointVector& w,
                     const std::vector<double>& pts) {
  const int d = g.dim();
  std::vector<double> q(static_cast<std::size_t>(d));
  g.node(x, q.data());
  double best = kInf;
  for (std::size_t p = 0; p < pts.size(); p += static_cast<std::size_t>(d)) {
    double s = 0;
    for (int k = 0; k < d; ++k)
      s += std::pow(w[k] * q[k] - pts[p + static_cast<std::size_t>(k)], 2);
    best = std::min(best, s);
  }
  return std::sqrt(best);
}

// Float32 storage: 2^-24 relative per value, and a margin for the double arithmetic.
constexpr double kFloatRounding = 6e-8;

// Levels of three kinds on a grid: a weighted ball (smooth), a box (kinks), and noise (a
// region of many small pieces, the hardest case for a point set's distance).
std::vector<double> test_level(std::mt19937_64& rng, const baker::GridSpec& g,
                               const fields::JointVector& w, int kind) {
  std::vector<double> level(g.node_count()), q(static_cast<std::size_t>(g.dim()));
  std::uniform_real_distribution<double> u(0, 1);
  Ball b = random_ball(rng, g, w);
  // Centred on a node, so that even a coarse grid has a node inside.
  for (int k = 0; k < g.dim(); ++k) {
    const double h = g.axes[k].spacing();
    b.c[k] = g.axes[k].min + h * std::round((b.c[k] - g.axes[k].min) / h);
  }
  for (std::uint64_t i = 0; i < level.size(); ++i) {
    g.node(i, q.data());
    if (kind == 0) level[i] = b.r(q.data()) - b.eps;
    if (kind == 1) {
      double m = -kInf;
      for (int k = 0; k < g.dim(); ++k)
        m = std::max(m, w[k] * std::abs(q[k] - b.c[k]) - 0.7 * b.eps);
      level[i] = m;
    }
    if (kind == 2) level[i] = u(rng) - 0.7;
  }
  return level;
}

}  // namespace

TEST_CASE("region_distance_field: the exact distance to the sampled set, by exhaustive search") {
  std::mt19937_64 rng(6);
  const std::vector<std::vector<int>> shapes = {{23}, {17, 13}, {9, 11, 8}, {6, 7, 5, 6}};
  for (const auto& counts : shapes)
    for (int kind = 0; kind < 3; ++kind) {
      const auto g = random_grid(rng, counts);
      const auto w = vec(random_weights(rng, g.dim()));
      const auto level = test_level(rng, g, w, kind);
      const auto s_in = sampled_set(g, level, w, true), s_out = sampled_set(g, level, w, false);
      for (bool signed_inside : {false, true}) {
        auto f = baker::region_distance_field(g, level, w, signed_inside, 2);
        if (!f) {  // noise on a tiny grid may leave one side empty
          INFO(f.error());
          CHECK(signed_inside);
          continue;
        }
        for (std::uint64_t x = 0; x < level.size(); ++x) {
          const bool in = level[x] <= 0;
          double expect = in ? (signed_inside ? -nearest_point(g, x, w, s_out) : 0.0)
                             : nearest_point(g, x, w, s_in);
          INFO("D = " << g.dim() << ", kind " << kind << ", signed " << signed_inside << ", node "
                      << x);
          REQUIRE(std::abs(f.value()[x] - expect) <= kFloatRounding * std::abs(expect) + 1e-12);
        }
      }
    }
}

TEST_CASE(
    "region_distance_field: 1-Lipschitz on every node pair, never above the inside-node distance") {
  std::mt19937_64 rng(7);
  const std::vector<std::vector<int>> shapes = {{41, 37}, {11, 13, 12}, {7, 8, 6, 7}};
  for (const auto& counts : shapes)
    for (int kind = 0; kind < 3; ++kind) {
      const auto g = random_grid(rng, counts);
      const auto w = vec(random_weights(rng, g.dim()));
      const auto level = test_level(rng, g, w, kind);
      auto f = baker::region_distance_field(g, level, w, false, 2);
      REQUIRE(f.ok());
      const std::uint64_t n = level.size();
      const auto d = static_cast<std::size_t>(g.dim());
      std::vector<double> u(n * d);  // weighted coordinates of every node
      for (std::uint64_t i = 0; i < n; ++i) {
        g.node(i, u.data() + i * d);
        for (std::size_t k = 0; k < d; ++k) u[i * d + k] *= w[static_cast<int>(k)];
      }
      const auto dist = [&](std::uint64_t x, std::uint64_t y) {
        double s2 = 0;
        for (std::size_t k = 0; k < d; ++k) s2 += std::pow(u[x * d + k] - u[y * d + k], 2);
        return std::sqrt(s2);
      };
      std::uint64_t pairs = 0, worse = 0, above = 0;
      for (std::uint64_t x = 0; x < n; ++x) {
        const double fx = f.value()[x];
        // The node-snapped distance, by exhaustive search over the inside nodes.
        double snapped = kInf;
        for (std::uint64_t p = 0; p < n; ++p)
          if (level[p] <= 0) snapped = std::min(snapped, dist(x, p));
        above += !(fx <= snapped * (1 + kFloatRounding));
        for (std::uint64_t y = x + 1; y < n; ++y, ++pairs) {
          const double fy = f.value()[y];
          worse += std::abs(fx - fy) > dist(x, y) + kFloatRounding * (std::abs(fx) + std::abs(fy));
        }
      }
      INFO("D = " << g.dim() << ", kind " << kind << ": " << worse << " of " << pairs
                  << " pairs break the bound, " << above
                  << " nodes above the inside-node distance");
      CHECK(worse == 0);
      CHECK(above == 0);
    }
}

TEST_CASE(
    "region_distance_field: against the analytic ball and box, within the bounds of the point "
    "set") {
  // f = d(x, S). Below: every crossing lies within eps_c (measured: its distance from the
  // true boundary) of Omega and inside nodes are in Omega, so f >= f* - eps_c. Above: the
  // nearest point of Omega lies in a cell that holds a point of S (the regions are larger
  // than a cell), so f <= f* + delta; where the boundary is flat on the scale of a cell its
  // section through the cell is the convex hull of that cell's crossings, within
  // delta / sqrt 2 of one of them (Jung), so f <= f* + delta / sqrt 2 + eps_c.
  std::mt19937_64 rng(8);
  const std::vector<std::vector<int>> shapes = {{121, 97}, {41, 37, 45}, {19, 23, 21, 17}};
  std::uniform_real_distribution<double> spread(0.8, 1.2);
  for (const auto& counts : shapes)
    for (int kind = 0; kind < 2; ++kind) {
      // Weighted extents within 20 % of each other, so that the region spans many cells on
      // every axis.
      const auto w = vec(random_weights(rng, static_cast<int>(counts.size())));
      fields::JointVector lo(w.size()), hi(w.size());
      for (int k = 0; k < w.size(); ++k) {
        lo[k] = -spread(rng) / w[k];
        hi[k] = lo[k] + 3.0 * spread(rng) / w[k];
      }
      const auto grid = baker::make_grid(lo, hi, counts);
      REQUIRE(grid.ok());
      const baker::GridSpec& g = grid.value();
      const Ball b = random_ball(rng, g, w);
      Box box{b.c, fields::JointVector(g.dim()), w};
      for (int k = 0; k < g.dim(); ++k) box.half[k] = 0.7 * b.eps / w[k];
      const auto exact = [&](const double* q) {
        return kind == 0 ? b.r(q) - b.eps : box.distance(q);
      };
      const std::uint64_t n = g.node_count();
      std::vector<double> level(n), q(static_cast<std::size_t>(g.dim()));
      for (std::uint64_t i = 0; i < n; ++i) {
        g.node(i, q.data());
        level[i] = kind == 0 ? b.r(q.data()) - b.eps : box.level(q.data());
      }
      // eps_c: the crossings' distance from the true boundary.
      const auto s = sampled_set(g, level, w, true);
      double eps_c = 0;
      std::vector<double> p(static_cast<std::size_t>(g.dim()));
      for (std::size_t i = 0; i < s.size(); i += p.size()) {
        for (std::size_t k = 0; k < p.size(); ++k) p[k] = s[i + k] / w[static_cast<int>(k)];
        eps_c = std::max(eps_c, exact(p.data()));  // inside nodes give <= 0
      }
      const double delta = cell_diagonal(g, w);
      for (bool signed_inside : {false, true}) {
        auto f = baker::region_distance_field(g, level, w, signed_inside, 2);
        REQUIRE(f.ok());
        double above = 0, below = 0;
        for (std::uint64_t i = 0; i < n; ++i) {
          g.node(i, q.data());
          if (level[i] <= 0) continue;  // the outside; the inside is the same argument mirrored
          const double e = f.value()[i] - exact(q.data());
          const double r = kFloatRounding * f.value()[i];
          above = std::max(above, e - r);
          below = std::max(below, -e - r);
        }
        INFO("D = " << g.dim() << (kind ? " box" : " ball") << ", signed " << signed_inside
                    << ": above by " << above / delta << " delta, below by " << below << " (eps_c "
                    << eps_c << ")");
        CHECK(below <= eps_c + 1e-12);
        CHECK(above <= delta / std::sqrt(2.0) + eps_c);
      }
    }
}

TEST_CASE("region_distance_field: first-order convergence, below the node-snapped error") {
  // The same weighted ball on grids refined by 2: the point set's covering radius halves, so
  // does the error, and it stays below the transform of the inside nodes alone (the boundary
  // snapped to nodes).
  const auto w = vec({1.0, 2.5});
  const Ball b{vec({0.13, -0.07}), w, 0.9};
  double previous = 0;
  for (int n : {41, 81, 161, 321}) {
    auto g = baker::make_grid(vec({-1.5, -1.0}), vec({1.5, 1.0}), {n, n});
    REQUIRE(g.ok());
    std::vector<double> level(g->node_count()), mask(level.size()), q(2);
    for (std::uint64_t i = 0; i < level.size(); ++i) {
      g->node(i, q.data());
      level[i] = b.r(q.data()) - b.eps;
      mask[i] = level[i] <= 0 ? 0.0 : kInf;
    }
    auto f = baker::region_distance_field(g.value(), level, w, false, 2);
    auto snapped = baker::squared_distance_transform(g.value(), mask, {w[0], w[1]}, 2);
    REQUIRE(f.ok());
    REQUIRE(snapped.ok());
    double err = 0, snapped_err = 0;
    for (std::uint64_t i = 0; i < mask.size(); ++i) {
      g->node(i, q.data());
      const double exact = std::max(0.0, b.r(q.data()) - b.eps);
      err = std::max(err, std::abs(f.value()[i] - exact));
      snapped_err = std::max(snapped_err, std::abs(std::sqrt(snapped.value()[i]) - exact));
    }
    const double delta = cell_diagonal(g.value(), w);
    INFO("n = " << n << ": max error " << err << " = " << err / delta << " delta, node-snapped "
                << snapped_err << " = " << snapped_err / delta << " delta");
    CHECK(err <= delta / std::sqrt(2.0));
    CHECK(err < snapped_err);
    if (previous > 0) CHECK(err <= 0.6 * previous);
    previous = err;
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
