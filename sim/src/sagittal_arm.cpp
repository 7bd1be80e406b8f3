#include "csef/sim/sagittal_arm.hpp"

#include <numbers>

namespace csef::sim {

namespace {
constexpr double kHalfPi = std::numbers::pi / 2;
}  // namespace

Eigen::Vector2d planar_from_limb(const Vector4& q) noexcept {
  return {kHalfPi - q(1), -(q(3) + kHalfPi)};
}

Vector4 limb_from_planar(const Eigen::Vector2d& p) noexcept {
  return {0.0, kHalfPi - p(0), 0.0, -p(1) - kHalfPi};
}

fields::PlanarArm2 sagittal_planar_arm(const fields::UpperLimb4& arm) {
  fields::PlanarArm2 planar(arm.segments().upper_arm, arm.segments().forearm);
  // Both maps reverse the direction, so the upper limits become the lower ones.
  const Eigen::Vector4d lo = arm.info().lower.head<4>(), hi = arm.info().upper.head<4>();
  const Eigen::Vector2d a = planar_from_limb(hi), b = planar_from_limb(lo);
  planar.set_limits(a, b);
  return planar;
}

}  // namespace csef::sim
