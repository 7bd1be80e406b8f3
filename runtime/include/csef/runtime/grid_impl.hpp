// Template definitions of Grid<D> (included at the end of grid.hpp; do not include directly).
//
// Grid<1..7> are explicitly instantiated in libcsef_runtime (src/grid.cpp) and declared
// extern below, so consumers do not recompile the kernels; the code stays here so that the
// hot path is visible to the compiler in the library and header-only use remains possible.
// Only the multilinear query path is inline (and forced inline, whatever the caller's
// inlining budget); the Hermite query is called into the library (hermite_query).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "csef/runtime/detail/cell_location.hpp"
#include "csef/runtime/detail/hermite_kernel.hpp"
#include "csef/runtime/detail/linear_kernel.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::runtime {
namespace detail {

/// Dimension-independent validation behind Grid<D>::create (defined in src/grid.cpp).
/// Returns the first fault as one line, e.g. "axis 2: count 1 < 2".
Result<void> validate_grid(const Axis* axes, int dim, const std::vector<float>& values,
                           const std::vector<float>& gradients);

/// An out-of-bounds extension can overflow only for absurd distances (|q| ~ 1e308); the
/// contract says every output is finite, so it saturates (+max when inf - inf made a NaN).
inline double saturate(double v) noexcept {
  if (std::isfinite(v)) return v;
  return v < 0.0 ? -std::numeric_limits<double>::max() : std::numeric_limits<double>::max();
}

}  // namespace detail

template <int D>
Result<Grid<D>> Grid<D>::create(const std::array<Axis, D>& axes, std::vector<float> values,
                                std::vector<float> gradients) {
  if (Result<void> valid = detail::validate_grid(axes.data(), D, values, gradients); !valid) {
    return make_error(valid.error());
  }
  Grid grid;
  grid.axes_ = axes;
  for (int k = 0; k < D; ++k) {
    grid.box_.lo[k] = axes[k].min;
    grid.box_.hi[k] = axes[k].max;
  }
  std::size_t stride = 1;
  for (int k = D - 1; k >= 0; --k) {  // row-major: axis D-1 is contiguous
    grid.strides_[k] = stride;
    stride *= static_cast<std::size_t>(axes[k].count);
    grid.spacing_[k] = axes[k].spacing();
    grid.inv_spacing_[k] = 1.0 / grid.spacing_[k];
    grid.x_max_[k] = static_cast<double>(axes[k].count - 1);
    grid.last_cell_[k] = axes[k].count - 2;
  }
  grid.max_value_ = static_cast<double>(*std::max_element(values.begin(), values.end()));
  constexpr int kRecord = detail::kHermiteRecord<D>;
  for (int k = 0; k < D; ++k) grid.record_strides_[k] = grid.strides_[k] * kRecord;
  if (!gradients.empty()) {
    const std::size_t n = values.size();
    grid.records_.assign(n * kRecord, 0.0f);  // the padding lane (D even) stays zero
    for (std::size_t i = 0; i < n; ++i) {
      float* r = grid.records_.data() + i * kRecord;
      r[0] = values[i];
      for (int k = 0; k < D; ++k) r[k + 1] = gradients[i * D + k];
    }
  }
  grid.values_ = std::move(values);
  grid.gradients_ = std::move(gradients);
  return grid;
}

// The multilinear query path is force-inlined so that, despite the extern instantiations
// below, it lands in the caller's control loop (no call, and independent queries overlap in
// the CPU) even in a translation unit where GCC's inline-unit-growth limit is reached.
template <int D>
template <bool kHermite>
[[gnu::always_inline]] inline Sample<D> Grid<D>::evaluate(const Point& q) const noexcept {
  // One test per axis covers out of bounds and NaN, and an empty grid (inverted box).
  if (detail::outside_box<D>(q.data(), box_.lo.data(), box_.hi.data())) [[unlikely]] {
    return evaluate_outside<kHermite>(q);
  }
  return interior<kHermite>(q);
}

// q is inside the box (min <= q <= max on every axis).
template <int D>
template <bool kHermite>
[[gnu::always_inline]] inline Sample<D> Grid<D>::interior(const Point& q) const noexcept {
  std::array<double, D> t;
  const std::size_t node =
      detail::locate_cell<D>(q.data(), box_.lo.data(), inv_spacing_.data(), x_max_.data(),
                             last_cell_.data(), strides_.data(), t.data());

  Sample<D> s;
  s.status = Status::Ok;
  if constexpr (kHermite) {
    std::array<double, D> dt;
    s.value = detail::hermite_cell<D>(records_.data() + node * detail::kHermiteRecord<D>,
                                      record_strides_.data(), t.data(), spacing_.data(), dt.data());
    for (int k = 0; k < D; ++k) s.gradient[k] = dt[k] * inv_spacing_[k];
  } else {
    std::array<double, D> dt;
    s.value = detail::reduce_linear<D>(values_.data() + node, strides_.data(), t.data(), dt.data());
    for (int k = 0; k < D; ++k) s.gradient[k] = dt[k] * inv_spacing_[k];
  }
  return s;
}

// Out of line and marked cold: keeps the fast path small, and these cases are rare.
template <int D>
template <bool kHermite>
[[gnu::noinline, gnu::cold]] Sample<D> Grid<D>::evaluate_outside(const Point& q) const noexcept {
  Sample<D> s;
  if (values_.empty() || box_.inverted()) return s;  // value 0, gradient 0, NotLoaded
  for (int k = 0; k < D; ++k) {
    if (!std::isfinite(q[k])) {
      s.value = max_value_;
      s.status = Status::InvalidInput;
      return s;
    }
  }
  Point qc;
  for (int k = 0; k < D; ++k) qc[k] = std::min(std::max(q[k], box_.lo[k]), box_.hi[k]);
  s = interior<kHermite>(qc);
  // First-order extension from the nearest box point: continuous in value at the box
  // surface, and the gradient keeps pointing the way the field rises inside.
  double v = s.value;
  for (int k = 0; k < D; ++k) v += s.gradient[k] * (q[k] - qc[k]);
  s.value = detail::saturate(v);
  s.status = Status::OutOfBounds;
  return s;
}

// The Hermite query, compiled in the library (extern template below) with the whole kernel
// flattened into it: straight-line code for the given D, and a caller pays one call.
template <int D>
[[gnu::flatten]] Sample<D> Grid<D>::hermite_query(const Point& q) const noexcept {
  return evaluate<true>(q);
}

template <int D>
[[gnu::always_inline]] inline Sample<D> Grid<D>::sample(const Point& q) const noexcept {
  return mode_ == Interpolation::CubicHermite ? hermite_query(q) : evaluate<false>(q);
}

template <int D>
[[gnu::always_inline]] inline Sample<D> Grid<D>::sample_multilinear(const Point& q) const noexcept {
  return evaluate<false>(q);
}

// records_ is empty exactly when gradients_ is (create() builds one from the other; a
// moved-from grid has neither, and its inverted box sends it to the NotLoaded path).
template <int D>
[[gnu::always_inline]] inline Sample<D> Grid<D>::sample_hermite(const Point& q) const noexcept {
  return records_.empty() ? evaluate<false>(q) : hermite_query(q);
}

template <int D>
void Grid<D>::sample_batch(const double* q, std::size_t n, double* values, double* gradients,
                           Status* status) const noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    Sample<D> s;
    if (q != nullptr) {
      s = sample(Eigen::Map<const Point>(q + i * D));
    } else if (!empty()) {  // no coordinates at all: an invalid query, answered as NaN is
      s.value = max_value_;
      s.status = Status::InvalidInput;
    }
    if (values != nullptr) values[i] = s.value;
    if (gradients != nullptr) {
      Eigen::Map<Point> out(gradients + i * D);
      out = s.gradient;
    }
    if (status != nullptr) status[i] = s.status;
  }
}

template <int D>
Result<void> Grid<D>::set_interpolation(Interpolation mode) {
  switch (mode) {
    case Interpolation::Multilinear:
      mode_ = mode;
      return {};
    case Interpolation::CubicHermite:
      if (gradients_.empty()) {
        return make_error("interpolation: cubic Hermite needs node gradients; this grid has none");
      }
      mode_ = mode;
      return {};
  }
  return make_error("interpolation: unknown mode " + std::to_string(static_cast<int>(mode)));
}

extern template class Grid<1>;
extern template class Grid<2>;
extern template class Grid<3>;
extern template class Grid<4>;
extern template class Grid<5>;
extern template class Grid<6>;
extern template class Grid<7>;

}  // namespace csef::runtime
