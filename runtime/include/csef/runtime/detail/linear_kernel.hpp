// The n-linear kernel: value and analytic t-space gradient of the interpolant in one cell.
//
// The 2^D corners are reduced one axis at a time in forward mode: each partial result
// carries its value and its derivatives with respect to the axes already reduced. Reducing
// axis k turns the pair (a at t_k = 0, b at t_k = 1) into a + t_k (b - a), whose
// t_k-derivative is the difference b - a that the lerp needs anyway, and lerps the carried
// derivatives the same way. The gradient thus costs little more than the value, and it is
// exact: the derivative of the same interpolant, not a difference quotient.
//
// Speed: the two corners along the last axis are adjacent in memory (row-major), so they
// are loaded together as one 8-byte pair and converted to two doubles in one instruction,
// and axes 0..D-2 are reduced on such pairs, two lanes at a time; the last axis is reduced
// at the end. That halves the loads, conversions and lerps against a scalar reduction.
// Everything is fixed-size and force-inlined, so for a given D the compiler emits straight
// code: no loop counters, no branches per corner. (GCC/Clang vector extensions; SSE2 for
// the pair load when available, a portable load otherwise.)
#pragma once

#include <array>
#include <cstddef>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace csef::runtime::detail {

/// Two doubles: the last-axis corner pair (lane 0 at t_{D-1} = 0, lane 1 at t_{D-1} = 1).
using Pair = double __attribute__((vector_size(16)));

/// Loads p[0], p[1] (floats) as a Pair. p needs only float alignment.
[[gnu::always_inline]] inline Pair load_pair(const float* p) noexcept {
#if defined(__SSE2__)
  double bits;
  std::memcpy(&bits, p, sizeof bits);  // one unaligned 8-byte load, no aliasing issue
  return _mm_cvtps_pd(_mm_castpd_ps(_mm_set_sd(bits)));
#else
  return Pair{static_cast<double>(p[0]), static_cast<double>(p[1])};
#endif
}

/// Partial over axes K..D-2 (the last axis still in the lanes): value pair and the
/// derivative pairs d/dt_m, m = K..D-2 (index m - K).
template <int D, int K>
struct LinearPartial {
  Pair value;
  std::array<Pair, D - 1 - K> dt;
};

template <int D, int K>
[[gnu::always_inline]] inline LinearPartial<D, K> reduce_linear_pairs(const float* p,
                                                                      const std::size_t* stride,
                                                                      const double* t) noexcept {
  if constexpr (K == D - 1) {
    return {load_pair(p), {}};
  } else {
    const LinearPartial<D, K + 1> a = reduce_linear_pairs<D, K + 1>(p, stride, t);
    const LinearPartial<D, K + 1> b = reduce_linear_pairs<D, K + 1>(p + stride[K], stride, t);
    const double tk = t[K];
    LinearPartial<D, K> r;
    const Pair diff = b.value - a.value;
    r.value = a.value + tk * diff;
    r.dt[0] = diff;
    for (int m = 0; m < D - K - 2; ++m) r.dt[m + 1] = a.dt[m] + tk * (b.dt[m] - a.dt[m]);
    return r;
  }
}

/// Value and t-space gradient of the n-linear interpolant of the cell whose first corner is
/// `p`: `stride[k]` is the node stride of axis k (stride[D-1] == 1), `t[k]` in [0, 1].
template <int D>
[[gnu::always_inline]] inline double reduce_linear(const float* p, const std::size_t* stride,
                                                   const double* t, double* dt) noexcept {
  const LinearPartial<D, 0> r = reduce_linear_pairs<D, 0>(p, stride, t);
  const double tl = t[D - 1];
  const double diff = r.value[1] - r.value[0];
  for (int m = 0; m < D - 1; ++m) dt[m] = r.dt[m][0] + tl * (r.dt[m][1] - r.dt[m][0]);
  dt[D - 1] = diff;
  return r.value[0] + tl * diff;
}

}  // namespace csef::runtime::detail
