// The two steps every in-box query takes before it interpolates: the box test and the cell
// location. Grid<D> answers queries with them, and bench_lookup's contract floor times them
// alone, so what the floor measures is the runtime's own code, not a copy of it.
#pragma once

#include <algorithm>
#include <cstddef>

namespace csef::runtime::detail {

/// True when q (axis units) is outside [lo, hi] on some axis or has a NaN coordinate (NaN
/// fails both comparisons). An inverted box (lo = +inf, hi = -inf) has every q outside. One
/// comparison pair per axis, combined without branches, so the caller takes one
/// well-predicted branch.
template <int D>
[[gnu::always_inline]] inline bool outside_box(const double* q, const double* lo,
                                               const double* hi) noexcept {
  int outside = 0;
  for (int k = 0; k < D; ++k) {
    outside |= static_cast<int>(!(q[k] >= lo[k])) | static_cast<int>(!(q[k] <= hi[k]));
  }
  return outside != 0;
}

/// The cell of an in-box q: per axis the cell coordinate x = (q - lo) / h, its index
/// floor(x) clamped to [0, count - 2] and the local coordinate t = x - index in [0, 1].
/// Returns the node offset of the cell's first corner (the sum of index * stride) and writes
/// t. q >= lo, so x >= 0 and truncation is floor; min(x, x_max) only absorbs the last ulp of
/// x at q = hi. The last axis is contiguous (stride 1), so it needs no multiply.
///   inv_h: 1 / spacing per axis (1 / axis unit); x_max: count - 1; last_cell: count - 2;
///   stride: node stride per axis (stride[D-1] == 1).
template <int D>
[[gnu::always_inline]] inline std::size_t locate_cell(const double* q, const double* lo,
                                                      const double* inv_h, const double* x_max,
                                                      const int* last_cell,
                                                      const std::size_t* stride,
                                                      double* t) noexcept {
  std::size_t node = 0;
  for (int k = 0; k < D; ++k) {
    const double x = std::min((q[k] - lo[k]) * inv_h[k], x_max[k]);
    const int i = std::min(static_cast<int>(x), last_cell[k]);
    t[k] = x - static_cast<double>(i);
    node += k == D - 1 ? static_cast<std::size_t>(i) : static_cast<std::size_t>(i) * stride[k];
  }
  return node;
}

}  // namespace csef::runtime::detail
