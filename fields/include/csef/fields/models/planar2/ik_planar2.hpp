// Closed-form inverse kinematics of the planar 2-DoF arm: the two elbow branches.
// With r = |t| the law of cosines fixes cos q2 = (r^2 - l1^2 - l2^2) / (2 l1 l2), so
// q2 = +acos or -acos (elbow "up" / "down") and q1 follows from the direction of t. The
// branches coincide on the annulus boundary r = l1 + l2 or r = |l1 - l2| and do not exist
// outside it.
#pragma once

#include <array>

#include <Eigen/Core>

#include "csef/fields/models/planar2/planar_arm2.hpp"

namespace csef::fields {

/// Radial tolerance (m): a target within this distance of the annulus boundary is treated
/// as on it (one branch, |t| clamped), so FK of the returned joints reaches the target to
/// within this distance plus rounding.
inline constexpr double kPlanar2ReachTolerance = 1e-9;

struct Planar2Branches {
  int count = 0;                       ///< 0 (outside the annulus), 1 (on it), 2 (inside)
  std::array<Eigen::Vector2d, 2> q{};  ///< joints (rad), raw atan2/acos values (not wrapped)
  std::array<int, 2> id{};             ///< branch id: 0 for q2 >= 0, 1 for q2 < 0
};

/// Both elbow branches reaching t (m, shoulder frame). Joint limits are not applied here:
/// that is the caller's business (see tsef.hpp), because a revolute joint may have several
/// representations q + 2 pi k inside its limits.
Planar2Branches ik_planar2(const PlanarArm2& arm, const Eigen::Vector2d& t,
                           double tol = kPlanar2ReachTolerance) noexcept;

}  // namespace csef::fields
