// Internal (used by plan_case2 and OnlinePlanner): one step of the Case 2 potential field,
// fixed-size, noexcept and allocation-free so that the online planner can call it every
// control tick.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "csef/planner/case2.hpp"

namespace csef::planner::detail {

/// The perturbation source: a seeded 64-bit Mersenne twister (inline state, no heap).
using Rng = std::mt19937_64;

/// A random unit vector: uniform in [-1, 1]^D, normalised (not uniform on the sphere, which
/// a perturbation of weight ~0.05 does not need; retried in the 1e-12 ball).
template <int D>
Eigen::Matrix<double, D, 1> random_unit(Rng& rng) noexcept {
  Eigen::Matrix<double, D, 1> v;
  for (;;) {
    for (int i = 0; i < D; ++i) {
      // 53 random bits to [-1, 1): std::uniform_real_distribution is not noexcept-specified.
      v[i] = static_cast<double>(rng() >> 11) * (2.0 / 9007199254740992.0) - 1.0;
    }
    const double n = v.norm();
    if (n > 1e-12) return v * (1.0 / n);  // one division, not D
  }
}

/// The checks every potential-field caller makes on its options; empty when valid.
inline const char* check_potential(const PotentialOptions& o) noexcept {
  if (!(o.step > 0.0) || !std::isfinite(o.step)) return "step must be finite and > 0 (rad)";
  if (!(o.w_goal > 0.0) || !std::isfinite(o.w_goal)) return "w_goal must be finite and > 0";
  if (!(o.w_grad >= 0.0) || !std::isfinite(o.w_grad)) return "w_grad must be finite and >= 0";
  if (!(o.w_noise >= 0.0) || !std::isfinite(o.w_noise)) return "w_noise must be finite and >= 0";
  if (!(o.goal_radius > 0.0) || !std::isfinite(o.goal_radius))
    return "goal_radius must be finite and > 0 (rad)";
  return nullptr;
}

/// The next posture from q towards q_d given grad f_e(q) (any finite vector; zero is fine):
///   d = w_goal u_goal - w_grad min(1, |q_d - q| / goal_radius) u_grad + w_noise xi,
///   q' = clamp(q + a d / |d|), or q' = q_d once |q_d - q| <= a (the final, straight step).
template <int D>
Eigen::Matrix<double, D, 1> potential_step(const Eigen::Matrix<double, D, 1>& q,
                                           const Eigen::Matrix<double, D, 1>& q_d,
                                           const Eigen::Matrix<double, D, 1>& grad,
                                           const Eigen::Matrix<double, D, 1>& lo,
                                           const Eigen::Matrix<double, D, 1>& hi,
                                           const PotentialOptions& o, Rng& rng) noexcept {
  using V = Eigen::Matrix<double, D, 1>;
  const V g = q_d - q;
  const double dist = g.norm();
  if (dist <= o.step) return q_d;
  V d = (o.w_goal / dist) * g;
  const double gn = grad.norm();
  if (gn > 1e-12 && o.w_grad > 0.0)
    d -= (o.w_grad * std::min(1.0, dist / o.goal_radius) / gn) * grad;
  if (o.w_noise > 0.0) d += o.w_noise * random_unit<D>(rng);
  const double dn = d.norm();
  if (!(dn > 1e-12)) return q;  // the terms cancel: only possible when w_goal <= w_grad + w_noise
  return (q + (o.step / dn) * d).cwiseMax(lo).cwiseMin(hi);
}

}  // namespace csef::planner::detail
