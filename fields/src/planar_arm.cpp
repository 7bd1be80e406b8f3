#include "csef/fields/planar_arm.hpp"

#include <cmath>
#include <numbers>

namespace csef::fields {

PlanarArm2::PlanarArm2(double l1, double l2) : l1_(l1), l2_(l2) {
  info_.name = "planar2";
  info_.dof = 2;
  info_.task_dim = 2;
  info_.joint_names = {"q1", "q2"};
  info_.joint_long_names = {"shoulder angle", "elbow angle"};
  info_.lower = JointVector::Constant(2, -std::numbers::pi);
  info_.upper = JointVector::Constant(2, std::numbers::pi);
}

Eigen::Vector2d PlanarArm2::fk(const Eigen::Vector2d& q) const noexcept {
  const double q12 = q[0] + q[1];
  return {l1_ * std::cos(q[0]) + l2_ * std::cos(q12), l1_ * std::sin(q[0]) + l2_ * std::sin(q12)};
}

Eigen::Matrix2d PlanarArm2::jacobian(const Eigen::Vector2d& q) const noexcept {
  const double q12 = q[0] + q[1];
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q12), c12 = std::cos(q12);
  Eigen::Matrix2d j;
  j << -l1_ * s1 - l2_ * s12, -l2_ * s12,  //
      l1_ * c1 + l2_ * c12, l2_ * c12;
  return j;
}

}  // namespace csef::fields
