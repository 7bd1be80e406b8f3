#include "csef/fields/models/planar2/ik_planar2.hpp"

#include <algorithm>
#include <cmath>

namespace csef::fields {

Planar2Branches ik_planar2(const PlanarArm2& arm, const Eigen::Vector2d& t, double tol) noexcept {
  Planar2Branches out;
  const double l1 = arm.l1(), l2 = arm.l2();
  const double r = t.norm();
  const double r_max = l1 + l2, r_min = std::abs(l1 - l2);
  if (!std::isfinite(r) || r > r_max + tol || r < r_min - tol) return out;
  // Clamp onto the annulus so that targets within tol of the boundary get the boundary
  // posture instead of a NaN from acos.
  const double rc = std::clamp(r, r_min, r_max);
  const double c2 = std::clamp((rc * rc - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  const bool on_boundary = r >= r_max - tol || r <= r_min + tol;
  const double base = std::atan2(t.y(), t.x());
  const double q2_abs = on_boundary ? (r >= r_max - tol ? 0.0 : std::acos(-1.0)) : std::acos(c2);
  const int n = on_boundary ? 1 : 2;
  for (int k = 0; k < n; ++k) {
    const double q2 = k == 0 ? q2_abs : -q2_abs;
    const double q1 = base - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    out.q[k] = Eigen::Vector2d(q1, q2);
    out.id[k] = k;
  }
  out.count = n;
  return out;
}

}  // namespace csef::fields
