// Shared helpers for the runtime tests: seeded random grids and independent reference
// functions (closed forms, never the code under test).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "csef/runtime/grid.hpp"

namespace csef::runtime::test {

// Dimensions as types, for TEMPLATE_TEST_CASE.
using D1 = std::integral_constant<int, 1>;
using D2 = std::integral_constant<int, 2>;
using D3 = std::integral_constant<int, 3>;
using D4 = std::integral_constant<int, 4>;
using D5 = std::integral_constant<int, 5>;
using D6 = std::integral_constant<int, 6>;
using D7 = std::integral_constant<int, 7>;

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Node counts per axis that keep grids small but non-trivial in every dimension.
constexpr int default_count(int dim) {
  constexpr int kCounts[] = {0, 50, 20, 10, 6, 5, 4, 4};
  return kCounts[dim];
}

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// Axes with random, non-dyadic bounds (so no accidental exactness) and `count` nodes.
template <int D>
std::array<Axis, D> random_axes(std::mt19937_64& rng, int count = default_count(D)) {
  std::array<Axis, D> axes;
  for (int k = 0; k < D; ++k) {
    const double lo = uniform(rng, -2.0, 1.0);
    axes[k] = Axis{lo, lo + uniform(rng, 0.5, 3.0), count};
  }
  return axes;
}

/// Axes whose node coordinates are exact binary fractions: min = -1 - k/4, spacing 1/4.
template <int D>
std::array<Axis, D> dyadic_axes(int count = default_count(D)) {
  std::array<Axis, D> axes;
  for (int k = 0; k < D; ++k) {
    const double lo = -1.0 - 0.25 * k;
    axes[k] = Axis{lo, lo + 0.25 * (count - 1), count};
  }
  return axes;
}

template <int D>
std::size_t node_count(const std::array<Axis, D>& axes) {
  std::size_t n = 1;
  for (const Axis& a : axes) n *= static_cast<std::size_t>(a.count);
  return n;
}

/// Row-major multi-index (axis 0 slowest) of flat node `node`.
template <int D>
std::array<int, D> node_index(const std::array<Axis, D>& axes, std::size_t node) {
  std::array<int, D> idx;
  for (int k = D - 1; k >= 0; --k) {
    idx[k] = static_cast<int>(node % static_cast<std::size_t>(axes[k].count));
    node /= static_cast<std::size_t>(axes[k].count);
  }
  return idx;
}

template <int D>
Vec<D> node_point(const std::array<Axis, D>& axes, std::size_t node) {
  const std::array<int, D> idx = node_index<D>(axes, node);
  Vec<D> q;
  for (int k = 0; k < D; ++k) q[k] = axes[k].node(idx[k]);
  return q;
}

/// Uniform random point in [min - margin, max + margin] on every axis.
template <int D>
Vec<D> random_point(std::mt19937_64& rng, const std::array<Axis, D>& axes, double margin = 0.0) {
  Vec<D> q;
  for (int k = 0; k < D; ++k) q[k] = uniform(rng, axes[k].min - margin, axes[k].max + margin);
  return q;
}

/// Random point strictly inside a random cell, with every local coordinate in [lo, 1 - lo]:
/// away from cell faces, so finite differences stay inside one polynomial piece.
template <int D>
Vec<D> random_cell_interior(std::mt19937_64& rng, const std::array<Axis, D>& axes,
                            double lo = 0.1) {
  Vec<D> q;
  for (int k = 0; k < D; ++k) {
    const int cell = std::uniform_int_distribution<int>(0, axes[k].count - 2)(rng);
    q[k] = axes[k].node(cell) + axes[k].spacing() * uniform(rng, lo, 1.0 - lo);
  }
  return q;
}

inline std::vector<float> random_values(std::mt19937_64& rng, std::size_t n, double lo = -1.0,
                                        double hi = 1.0) {
  std::vector<float> v(n);
  for (float& x : v) x = static_cast<float>(uniform(rng, lo, hi));
  return v;
}

/// A multilinear function of the normalised coordinates u_k = (q_k - min_k) / h_k:
/// f(u) = sum over axis subsets S of c_S prod_{k in S} u_k, with small integer c_S. Its node
/// values are integers below 2^24, so float storage is exact and the interpolant must
/// reproduce f up to double rounding.
template <int D>
struct MultilinearFn {
  std::array<Axis, D> axes;
  std::array<double, (1 << D)> coeff;

  static MultilinearFn random(std::mt19937_64& rng, const std::array<Axis, D>& axes) {
    MultilinearFn f{axes, {}};
    for (double& c : f.coeff) {
      c = std::uniform_int_distribution<int>(1, 8)(rng);  // nonzero, so every term matters
      if (rng() % 2) c = -c;
    }
    return f;
  }

  Vec<D> normalised(const Vec<D>& q) const {
    Vec<D> u;
    for (int k = 0; k < D; ++k) u[k] = (q[k] - axes[k].min) / axes[k].spacing();
    return u;
  }

  double value(const Vec<D>& q) const {
    const Vec<D> u = normalised(q);
    double sum = 0.0;
    for (int s = 0; s < (1 << D); ++s) {
      double term = coeff[s];
      for (int k = 0; k < D; ++k) {
        if (s & (1 << k)) term *= u[k];
      }
      sum += term;
    }
    return sum;
  }

  Vec<D> gradient(const Vec<D>& q) const {
    const Vec<D> u = normalised(q);
    Vec<D> g = Vec<D>::Zero();
    for (int j = 0; j < D; ++j) {
      for (int s = 0; s < (1 << D); ++s) {
        if (!(s & (1 << j))) continue;
        double term = coeff[s];
        for (int k = 0; k < D; ++k) {
          if (k != j && (s & (1 << k))) term *= u[k];
        }
        g[j] += term;
      }
      g[j] /= axes[j].spacing();
    }
    return g;
  }

  /// Largest |f| over the box: a bound for rounding tolerances.
  double scale() const {
    double s = 0.0;
    for (int c = 0; c < (1 << D); ++c) {
      double term = std::fabs(coeff[c]);
      for (int k = 0; k < D; ++k) {
        if (c & (1 << k)) term *= axes[k].count - 1;
      }
      s += term;
    }
    return s;
  }

  /// Node values, computed on the integer node indices (exact).
  std::vector<float> node_values() const {
    const std::size_t n = node_count<D>(axes);
    std::vector<float> v(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<int, D> idx = node_index<D>(axes, i);
      double sum = 0.0;
      for (int s = 0; s < (1 << D); ++s) {
        double term = coeff[s];
        for (int k = 0; k < D; ++k) {
          if (s & (1 << k)) term *= idx[k];
        }
        sum += term;
      }
      v[i] = static_cast<float>(sum);
      REQUIRE(static_cast<double>(v[i]) == sum);  // exactly representable by construction
    }
    return v;
  }
};

/// Builds a grid and fails the test with the library's message if create() refuses it.
template <int D>
Grid<D> make_grid(const std::array<Axis, D>& axes, std::vector<float> values,
                  std::vector<float> gradients = {}) {
  Result<Grid<D>> g = Grid<D>::create(axes, std::move(values), std::move(gradients));
  INFO(g.error());
  REQUIRE(g.ok());
  return std::move(g).value();
}

/// A smooth test field with its exact gradient (float-rounded at the nodes).
template <int D>
double smooth_value(const Vec<D>& q) {
  double v = 0.0;
  for (int k = 0; k < D; ++k) v += std::sin(1.3 * q[k] + 0.2 * k) * (1.0 + 0.1 * k);
  double p = 1.0;
  for (int k = 0; k < D; ++k) p *= std::cos(0.7 * q[k]);
  return v + p;
}

template <int D>
Vec<D> smooth_gradient(const Vec<D>& q) {
  Vec<D> g;
  for (int j = 0; j < D; ++j) {
    double p = -0.7 * std::sin(0.7 * q[j]);
    for (int k = 0; k < D; ++k) {
      if (k != j) p *= std::cos(0.7 * q[k]);
    }
    g[j] = 1.3 * std::cos(1.3 * q[j] + 0.2 * j) * (1.0 + 0.1 * j) + p;
  }
  return g;
}

/// Node values and node gradients of smooth_value on `axes`.
template <int D>
std::pair<std::vector<float>, std::vector<float>> smooth_field(const std::array<Axis, D>& axes) {
  const std::size_t n = node_count<D>(axes);
  std::vector<float> v(n), g(n * D);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> q = node_point<D>(axes, i);
    v[i] = static_cast<float>(smooth_value<D>(q));
    const Vec<D> gi = smooth_gradient<D>(q);
    for (int k = 0; k < D; ++k) g[i * D + k] = static_cast<float>(gi[k]);
  }
  return {std::move(v), std::move(g)};
}

/// Bitwise equality of two doubles (the AnyGrid/Grid and thread agreement tests).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace csef::runtime::test
