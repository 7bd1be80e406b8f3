// The timed loops of bench_lookup: one pass of n queries through the lean floor, the
// multilinear query and the Hermite query. bench_lookup compiles them in its own translation
// unit; bench_lookup_heavy compiles them in lookup_heavy_tu.cpp, next to other heavy code,
// and calls them from the timing code in bench_lookup.cpp (a caller whose compiler has
// little inlining budget left).
#pragma once

#include <array>
#include <cstddef>

#include "csef/runtime/grid.hpp"

namespace csef::bench {

// The floor: the least any lookup of this grid must do. Per axis the cell index, truncated
// (the queries are in the box, so x >= 0) and clamped to the last cell in integers (q = max
// would otherwise read past the grid); then the 2^D corner floats loaded and summed in float,
// their offsets folded from the strides at compile time. No double conversion of the node
// data, no interpolation weights, no gradient, no bounds or NaN test.
template <int D>
class LeanFloor {
 public:
  explicit LeanFloor(const runtime::Grid<D>& grid) : values_(grid.values().data()) {
    std::size_t stride = 1;
    for (int k = D - 1; k >= 0; --k) {
      const runtime::Axis& a = grid.axes()[k];
      min_[k] = a.min;
      inv_h_[k] = 1.0 / a.spacing();
      last_[k] = a.count - 2;
      stride_[k] = stride;
      stride *= static_cast<std::size_t>(a.count);
    }
  }

  [[gnu::always_inline]] double operator()(const double* q) const noexcept {
    std::size_t node = 0;
    for (int k = 0; k < D; ++k) {
      const int i = static_cast<int>((q[k] - min_[k]) * inv_h_[k]);
      node += static_cast<std::size_t>(i < last_[k] ? i : last_[k]) * stride_[k];
    }
    return static_cast<double>(corners<0>(values_ + node));
  }

 private:
  template <int K>
  [[gnu::always_inline]] float corners(const float* p) const noexcept {
    if constexpr (K == D) {
      return *p;
    } else {
      return corners<K + 1>(p) + corners<K + 1>(p + stride_[K]);
    }
  }

  const float* values_;
  std::array<double, D> min_{}, inv_h_{};
  std::array<int, D> last_{};
  std::array<std::size_t, D> stride_{};
};

// Folds one result into the per-query sum (as the floor does), so the loop-carried chain
// is one add per query for every variant.
template <int D>
[[gnu::always_inline]] inline double fold(const runtime::Sample<D>& r) noexcept {
  double l = r.value;
  for (int k = 0; k < D; ++k) l += r.gradient[k];
  return l;
}

template <int D>
double floor_pass(const LeanFloor<D>& floor, const double* q, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += floor(q + i * D);
  return s;
}

template <int D>
double linear_pass(const runtime::Grid<D>& grid, const double* q, std::size_t n) {
  using Point = typename runtime::Grid<D>::Point;
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    s += fold(grid.sample_multilinear(Eigen::Map<const Point>(q + i * D)));
  return s;
}

template <int D>
double hermite_pass(const runtime::Grid<D>& grid, const double* q, std::size_t n) {
  using Point = typename runtime::Grid<D>::Point;
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    s += fold(grid.sample_hermite(Eigen::Map<const Point>(q + i * D)));
  return s;
}

#define CSEF_BENCH_LOOKUP_PASSES(EXTERN, D)                                                   \
  EXTERN template double floor_pass<D>(const LeanFloor<D>&, const double*, std::size_t);      \
  EXTERN template double linear_pass<D>(const runtime::Grid<D>&, const double*, std::size_t); \
  EXTERN template double hermite_pass<D>(const runtime::Grid<D>&, const double*, std::size_t);

}  // namespace csef::bench
