// The tensor-product cubic Hermite kernel with zero mixed derivatives ("zero twist").
//
// Per node we store f and its D first derivatives g_j. The full tensor-product Hermite
// element would also need every mixed derivative d^|S| f / prod_{k in S} dq_k, |S| >= 2; we
// take those as zero. The interpolant in one cell is then
//
//   H(t) = sum_c [ f_c prod_k phi_{c_k}(t_k) + sum_j h_j g_{c,j} psi_{c_j}(t_j) prod_{k!=j}
//   phi_{c_k}(t_k) ]
//
// with the cubic Hermite basis phi_0 = (1+2t)(1-t)^2, phi_1 = t^2 (3-2t), psi_0 = t (1-t)^2,
// psi_1 = t^2 (t-1). On a cell face t_j in {0, 1} the value and the tangential derivatives
// depend only on the face nodes' f and tangential g, and the normal derivative only on the
// face nodes' g_j (the mixed terms that could enter it are the zeros): both neighbouring
// cells see the same data, so H is C1 across faces. Zero twists need no extra storage or
// bandwidth, keep every cell's data local to its corners, and are exact on the Hermite
// space without cross terms (e.g. any sum of 1-D cubics); the price is O(h^2) accuracy on
// cross terms such as x*y instead of O(h^4). See docs/runtime.md.
//
// Evaluation. Every node is one record of D + 1 floats, (f, g_0, ..., g_{D-1}) (the grid
// converts the file's separate value and gradient arrays to this interleaved layout once, at
// create()), so a cell's data is 2^D records and a record is one or two cache lines at most.
// Written per record slot ("lane" l = 0 for f, l = j + 1 for g_j), H is a sum over lanes of
// tensor products, and along every axis k each lane is reduced with its own weights: phi on
// every lane but g_k's, which takes h_k psi. The lanes are independent, so the reduction runs
// on all of them at once, two doubles per SSE2 register (lane pairs (0,1), (2,3), ...), the
// same straight-line forward-mode reduction as the linear kernel: a partial over axes K..D-1
// carries the lane vector and its derivatives d/dt_m, m >= K. Value and gradient are the lane
// sums at the end. For D even a record is padded with a zero lane to D + 2 floats, which lets
// the partials carry one lane pair less once the last axis is reduced (kPartialPairs).
//
// Since phi_0 = 1 - phi_1, a phi lane reduces as A + phi_1 (B - A) with t-derivative
// phi_1' (B - A): the difference is shared, as in the lerp. The psi lane is rewritten the
// same way, h (psi_0 A + psi_1 B) = alpha A + beta (B - A) with alpha = h (psi_0 + psi_1),
// beta = h psi_1, so the one lane pair holding it costs a single extra multiply.
#pragma once

#include <array>
#include <cstddef>
#include <utility>

#include "csef/runtime/detail/linear_kernel.hpp"

namespace csef::runtime::detail {

/// Lane pairs per node record: f and the D gradient components, with a zero in the last
/// lane when D + 1 is odd (D even).
template <int D>
inline constexpr int kHermitePairs = (D + 2) / 2;
/// Floats per node record (D + 1, rounded up to even).
template <int D>
inline constexpr int kHermiteRecord = 2 * kHermitePairs<D>;
/// Lane pairs of a partial over axes K..D-1. For D even, once the last axis is reduced the
/// last pair is (g_{D-1} slot, padding): the slot now takes phi weights along every remaining
/// axis, like f, and the padding lane is exactly zero (zero data, linear reduction), so the
/// pair is added onto pair (f, g_0) and one pair less is carried through the outer axes.
template <int D, int K>
inline constexpr int kPartialPairs = (D % 2 == 0 && K < D) ? kHermitePairs<D> - 1
                                                           : kHermitePairs<D>;

/// Weights of one axis at local coordinate t (spacing h). For the phi lanes: phi_1 and
/// dphi_1/dt. For the lane pair that holds g_k (pair (k + 1) / 2): per-lane alpha, beta and
/// their t-derivatives gamma, delta, with the phi lane of that pair at (1, phi_1, 0, phi_1').
struct HermiteAxis {
  double phi1, dphi1;
  Pair alpha, beta, gamma, delta;
};

template <int k>
[[gnu::always_inline]] inline HermiteAxis hermite_axis(double t, double h) noexcept {
  const double u = 1.0 - t;
  HermiteAxis w;
  w.phi1 = t * t * (3.0 - 2.0 * t);
  w.dphi1 = 6.0 * t * u;
  const double a = h * t * u * (u - t);      // h (psi_0 + psi_1)
  const double b = -h * t * t * u;           // h psi_1
  const double c = h * (1.0 - 6.0 * t * u);  // h (psi_0' + psi_1')
  const double d = h * t * (3.0 * t - 2.0);  // h psi_1'
  if constexpr ((k + 1) % 2 == 1) {          // g_k in lane 1 of its pair
    w.alpha = Pair{1.0, a};
    w.beta = Pair{w.phi1, b};
    w.gamma = Pair{0.0, c};
    w.delta = Pair{w.dphi1, d};
  } else {  // g_k in lane 0 of its pair
    w.alpha = Pair{a, 1.0};
    w.beta = Pair{b, w.phi1};
    w.gamma = Pair{c, 0.0};
    w.delta = Pair{d, w.dphi1};
  }
  return w;
}

/// The partial result after reducing axes K..D-1: lane pairs and their derivatives d/dt_m
/// (index m - K).
template <int D, int K>
struct HermitePartial {
  std::array<Pair, kPartialPairs<D, K>> v;
  std::array<std::array<Pair, kPartialPairs<D, K>>, D - K> d;
};

/// Reduces the sub-cube of records starting at `r` over axes K..D-1. `stride[k]` is the
/// record stride of axis k in floats (kHermiteRecord<D> times the node stride).
template <int D, int K>
[[gnu::always_inline]] inline HermitePartial<D, K> reduce_hermite(const float* r,
                                                                  const std::size_t* stride,
                                                                  const HermiteAxis* w) noexcept {
  if constexpr (K == D) {
    HermitePartial<D, K> out;
    for (int p = 0; p < kHermitePairs<D>; ++p) out.v[p] = load_pair(r + 2 * p);
    return out;
  } else {
    constexpr int P = kPartialPairs<D, K + 1>;  // pairs of the inputs
    const HermitePartial<D, K + 1> a = reduce_hermite<D, K + 1>(r, stride, w);
    const HermitePartial<D, K + 1> b = reduce_hermite<D, K + 1>(r + stride[K], stride, w);
    const HermiteAxis& x = w[K];
    constexpr int kPsi = (K + 1) / 2;  // the pair holding g_K
    std::array<Pair, P> v;
    std::array<std::array<Pair, P>, D - K> d;
    for (int p = 0; p < P; ++p) {
      const Pair diff = b.v[p] - a.v[p];
      if (p == kPsi) {
        v[p] = x.alpha * a.v[p] + x.beta * diff;
        d[0][p] = x.gamma * a.v[p] + x.delta * diff;
      } else {
        v[p] = a.v[p] + x.phi1 * diff;
        d[0][p] = x.dphi1 * diff;
      }
    }
    for (int m = 0; m < D - K - 1; ++m) {
      for (int p = 0; p < P; ++p) {
        const Pair diff = b.d[m][p] - a.d[m][p];
        d[m + 1][p] = p == kPsi ? x.alpha * a.d[m][p] + x.beta * diff : a.d[m][p] + x.phi1 * diff;
      }
    }
    HermitePartial<D, K> out;
    constexpr int Q = kPartialPairs<D, K>;  // P, or P - 1 when the last pair folds
    for (int p = 0; p < Q; ++p) {
      out.v[p] = v[p];
      for (int m = 0; m < D - K; ++m) out.d[m][p] = d[m][p];
    }
    if constexpr (Q < P) {
      out.v[0] += v[P - 1];
      for (int m = 0; m < D - K; ++m) out.d[m][0] += d[m][P - 1];
    }
    return out;
  }
}

/// Sum of the lanes of a lane-pair vector (a padding lane holds an exact zero).
template <std::size_t P>
[[gnu::always_inline]] inline double lane_sum(const std::array<Pair, P>& v) noexcept {
  Pair s = v[0];
  for (std::size_t p = 1; p < P; ++p) s += v[p];
  return s[0] + s[1];
}

template <int D, int... k>
[[gnu::always_inline]] inline void fill_hermite_axes(HermiteAxis* w, const double* t,
                                                     const double* h,
                                                     std::integer_sequence<int, k...>) noexcept {
  ((w[k] = hermite_axis<k>(t[k], h[k])), ...);
}

/// Value and t-space gradient of the cubic Hermite interpolant of the cell whose first
/// record is `r` (interleaved records; `stride` in floats), local coordinates t, spacings h.
template <int D>
[[gnu::always_inline]] inline double hermite_cell(const float* r, const std::size_t* stride,
                                                  const double* t, const double* h,
                                                  double* dt) noexcept {
  std::array<HermiteAxis, D> w;
  fill_hermite_axes<D>(w.data(), t, h, std::make_integer_sequence<int, D>{});
  const HermitePartial<D, 0> out = reduce_hermite<D, 0>(r, stride, w.data());
  for (int m = 0; m < D; ++m) dt[m] = lane_sum(out.d[m]);
  return lane_sum(out.v);
}

}  // namespace csef::runtime::detail
