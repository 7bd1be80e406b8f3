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
// Evaluation is a depth-first reduction, axis D-1 innermost, in forward mode like the
// linear kernel. A partial over axes K..D-1 carries the accumulator `a` (the f slot plus
// the g_j slots of the reduced axes, which from then on have the same phi weights) with its
// derivatives d a / d t_m (m >= K), and the still pending slots g_j (j < K) with theirs.
#pragma once

#include <array>
#include <cstddef>

namespace csef::runtime::detail {

/// Cubic Hermite basis of one axis at t, and its t-derivatives. s0, s1, ds0, ds1 already
/// carry the factor h (spacing) that turns a q-derivative into a t-derivative.
struct HermiteBasis {
  double p0, p1, s0, s1;
  double dp0, dp1, ds0, ds1;
};

inline HermiteBasis hermite_basis(double t, double h) noexcept {
  const double u = 1.0 - t;
  const double t2 = t * t;
  const double u2 = u * u;
  HermiteBasis b;
  b.p0 = (1.0 + 2.0 * t) * u2;
  b.p1 = t2 * (3.0 - 2.0 * t);
  b.s0 = h * t * u2;
  b.s1 = -h * t2 * u;
  b.dp1 = 6.0 * t * u;
  b.dp0 = -b.dp1;
  b.ds0 = h * u * (1.0 - 3.0 * t);
  b.ds1 = h * t * (3.0 * t - 2.0);
  return b;
}

/// Partial result after reducing axes K..D-1 (index m - K for axis m in dt arrays).
template <int D, int K>
struct HermitePartial {
  double a;                                     // f slot + merged g_j slots, j >= K
  std::array<double, D - K> da;                 // d a / d t_m
  std::array<double, K> g;                      // pending slot g_j, j < K
  std::array<std::array<double, D - K>, K> dg;  // d g_j / d t_m
};

/// Reduces the sub-cube whose first node is `node` over axes K..D-1. `values` has one
/// float per node, `grads` D floats per node.
template <int D, int K>
inline HermitePartial<D, K> reduce_hermite(const float* values, const float* grads,
                                           std::size_t node, const std::size_t* stride,
                                           const HermiteBasis* basis) noexcept {
  if constexpr (K == D) {
    HermitePartial<D, K> r;
    r.a = static_cast<double>(values[node]);
    const float* g = grads + node * D;
    for (int j = 0; j < D; ++j) r.g[j] = static_cast<double>(g[j]);
    return r;
  } else {
    const HermitePartial<D, K + 1> A = reduce_hermite<D, K + 1>(values, grads, node, stride, basis);
    const HermitePartial<D, K + 1> B =
        reduce_hermite<D, K + 1>(values, grads, node + stride[K], stride, basis);
    const HermiteBasis& w = basis[K];
    HermitePartial<D, K> r;
    // Axis K's own slot g_K gets the psi weights and joins the accumulator.
    r.a = w.p0 * A.a + w.p1 * B.a + w.s0 * A.g[K] + w.s1 * B.g[K];
    r.da[0] = w.dp0 * A.a + w.dp1 * B.a + w.ds0 * A.g[K] + w.ds1 * B.g[K];
    for (int m = 0; m < D - K - 1; ++m) {
      r.da[m + 1] = w.p0 * A.da[m] + w.p1 * B.da[m] + w.s0 * A.dg[K][m] + w.s1 * B.dg[K][m];
    }
    // Pending slots of the outer axes get phi weights along axis K.
    for (int j = 0; j < K; ++j) {
      r.g[j] = w.p0 * A.g[j] + w.p1 * B.g[j];
      r.dg[j][0] = w.dp0 * A.g[j] + w.dp1 * B.g[j];
      for (int m = 0; m < D - K - 1; ++m) r.dg[j][m + 1] = w.p0 * A.dg[j][m] + w.p1 * B.dg[j][m];
    }
    return r;
  }
}

}  // namespace csef::runtime::detail
