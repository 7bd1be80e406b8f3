// The n-linear kernel: value and analytic t-space gradient of the interpolant in one cell.
//
// The 2^D corners are reduced one axis at a time, depth first (axis D-1 innermost), in
// forward mode: each partial result carries its value and its derivatives with respect to
// the axes already reduced. Reducing axis k turns the pair (a at t_k = 0, b at t_k = 1)
// into a + t_k (b - a), whose t_k-derivative is the difference b - a that the lerp needs
// anyway, and lerps the carried derivatives the same way. This costs about three flops per
// corner plus one per carried derivative: the gradient comes almost for free with the
// value, and it is exact (it is the derivative of the same interpolant, not a difference
// quotient). Everything is fixed-size, so with D known the compiler unrolls it completely
// and keeps the partials in registers: no loop counters, no branches per corner.
#pragma once

#include <array>
#include <cstddef>

namespace csef::runtime::detail {

/// Partial result after reducing axes K..D-1 of one sub-cube: value and d/dt_m for
/// m = K..D-1 (stored at index m - K).
template <int D, int K>
struct LinearPartial {
  double value;
  std::array<double, D - K> dt;
};

/// Reduces the sub-cube whose first corner is `p` (node values, float) over axes K..D-1.
/// `stride[k]` is the node stride of axis k, `t[k]` the local coordinate in [0, 1].
template <int D, int K>
[[gnu::always_inline]] inline LinearPartial<D, K> reduce_linear(const float* p,
                                                                const std::size_t* stride,
                                                                const double* t) noexcept {
  if constexpr (K == D) {
    return {static_cast<double>(*p), {}};
  } else {
    const LinearPartial<D, K + 1> a = reduce_linear<D, K + 1>(p, stride, t);
    const LinearPartial<D, K + 1> b = reduce_linear<D, K + 1>(p + stride[K], stride, t);
    const double tk = t[K];
    LinearPartial<D, K> r;
    const double diff = b.value - a.value;
    r.value = a.value + tk * diff;
    r.dt[0] = diff;
    for (int m = 0; m < D - K - 1; ++m) r.dt[m + 1] = a.dt[m] + tk * (b.dt[m] - a.dt[m]);
    return r;
  }
}

}  // namespace csef::runtime::detail
