// The timed loops of bench_lookup: one pass of n queries through the lean floor, the
// contract floor, the multilinear query and the Hermite query. bench_lookup compiles them in its
// own translation unit; bench_lookup_heavy compiles them in lookup_heavy_tu.cpp, next to other
// heavy code, and calls them from the timing code in bench_lookup.cpp (a caller whose compiler has
// little inlining budget left).
#pragma once

#include <array>
#include <cstddef>

#include "csef/runtime/detail/cell_location.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::bench {

// The 2^D corner floats of a cell summed in float, their offsets folded from the strides at
// compile time: the loads both floors below make, and nothing else.
template <int D>
class CornerSum {
 public:
  explicit CornerSum(const runtime::Grid<D>& grid) : values_(grid.values().data()) {
    std::size_t stride = 1;
    for (int k = D - 1; k >= 0; --k) {
      stride_[k] = stride;
      stride *= static_cast<std::size_t>(grid.axes()[k].count);
    }
  }

  /// Node strides per axis (stride[D-1] == 1).
  const std::size_t* strides() const noexcept { return stride_.data(); }

  /// The sum of the corners of the cell whose first corner is node `node`.
  [[gnu::always_inline]] float operator()(std::size_t node) const noexcept {
    return corners<0>(values_ + node);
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
  std::array<std::size_t, D> stride_{};
};

// The floor: the least any lookup of this grid must do. Per axis the cell index, truncated
// (the queries are in the box, so x >= 0) and clamped to the last cell in integers (q = max
// would otherwise read past the grid); then the corner sum. No double conversion of the node
// data, no interpolation weights, no gradient, no bounds or NaN test.
template <int D>
class LeanFloor {
 public:
  explicit LeanFloor(const runtime::Grid<D>& grid) : sum_(grid) {
    for (int k = 0; k < D; ++k) {
      const runtime::Axis& a = grid.axes()[k];
      min_[k] = a.min;
      inv_h_[k] = 1.0 / a.spacing();
      last_[k] = a.count - 2;
    }
  }

  [[gnu::always_inline]] double operator()(const double* q) const noexcept {
    std::size_t node = 0;
    for (int k = 0; k < D; ++k) {
      const int i = static_cast<int>((q[k] - min_[k]) * inv_h_[k]);
      node += static_cast<std::size_t>(i < last_[k] ? i : last_[k]) * sum_.strides()[k];
    }
    return static_cast<double>(sum_(node));
  }

 private:
  CornerSum<D> sum_;
  std::array<double, D> min_{}, inv_h_{};
  std::array<int, D> last_{};
};

// The contract floor: the lean floor plus what the query contract makes every in-box query
// do before it interpolates, with the runtime's own code for it (detail/cell_location.hpp):
// the box test with its branch (status per query, NaN caught), and the cell location with
// the local coordinates t clamped in double (every interpolant needs t). The t are folded into
// the result so that the compiler keeps them. Queries outside the box return 0 (the benchmark
// has none). What a kernel costs on top of this is its interpolation; what this costs on top of
// the lean floor is the contract.
template <int D>
class ContractFloor {
 public:
  explicit ContractFloor(const runtime::Grid<D>& grid) : sum_(grid) {
    for (int k = 0; k < D; ++k) {
      const runtime::Axis& a = grid.axes()[k];
      lo_[k] = a.min;
      hi_[k] = a.max;
      inv_h_[k] = 1.0 / a.spacing();
      x_max_[k] = static_cast<double>(a.count - 1);
      last_[k] = a.count - 2;
    }
  }

  [[gnu::always_inline]] double operator()(const double* q) const noexcept {
    if (runtime::detail::outside_box<D>(q, lo_.data(), hi_.data())) [[unlikely]]
      return 0.0;
    std::array<double, D> t;
    const std::size_t node = runtime::detail::locate_cell<D>(
        q, lo_.data(), inv_h_.data(), x_max_.data(), last_.data(), sum_.strides(), t.data());
    double s = static_cast<double>(sum_(node));
    for (int k = 0; k < D; ++k) s += t[k];
    return s;
  }

 private:
  CornerSum<D> sum_;
  std::array<double, D> lo_{}, hi_{}, inv_h_{}, x_max_{};
  std::array<int, D> last_{};
};

// Folds one result into the per-query sum (as the floors do), so the loop-carried chain
// is one add per query for every variant.
template <int D>
[[gnu::always_inline]] inline double fold(double r) noexcept {
  return r;
}
template <int D>
[[gnu::always_inline]] inline double fold(const runtime::Sample<D>& r) noexcept {
  double l = r.value;
  for (int k = 0; k < D; ++k) l += r.gradient[k];
  return l;
}

// One timed pass: n queries q (row-major, n x D) through `query`, their results folded.
template <int D, class Query>
[[gnu::always_inline]] inline double pass(const Query& query, const double* q, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += fold<D>(query(q + i * D));
  return s;
}

template <int D>
double floor_pass(const LeanFloor<D>& floor, const double* q, std::size_t n) {
  return pass<D>(floor, q, n);
}

template <int D>
double contract_pass(const ContractFloor<D>& floor, const double* q, std::size_t n) {
  return pass<D>(floor, q, n);
}

// The two runtime queries as the pass calls them (force-inlined here too, so that only the
// runtime decides what is a call in the heavy translation unit).
template <int D, bool kHermite>
struct GridQuery {
  const runtime::Grid<D>& grid;
  [[gnu::always_inline]] runtime::Sample<D> operator()(const double* x) const noexcept {
    const Eigen::Map<const typename runtime::Grid<D>::Point> q(x);
    if constexpr (kHermite) {
      return grid.sample_hermite(q);
    } else {
      return grid.sample_multilinear(q);
    }
  }
};

template <int D>
double linear_pass(const runtime::Grid<D>& grid, const double* q, std::size_t n) {
  return pass<D>(GridQuery<D, false>{grid}, q, n);
}

template <int D>
double hermite_pass(const runtime::Grid<D>& grid, const double* q, std::size_t n) {
  return pass<D>(GridQuery<D, true>{grid}, q, n);
}

#define CSEF_BENCH_LOOKUP_PASSES(EXTERN, D)                                                     \
  EXTERN template double floor_pass<D>(const LeanFloor<D>&, const double*, std::size_t);        \
  EXTERN template double contract_pass<D>(const ContractFloor<D>&, const double*, std::size_t); \
  EXTERN template double linear_pass<D>(const runtime::Grid<D>&, const double*, std::size_t);   \
  EXTERN template double hermite_pass<D>(const runtime::Grid<D>&, const double*, std::size_t);

}  // namespace csef::bench
