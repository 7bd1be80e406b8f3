// CartesianPose: an end-effector pose (position and unit quaternion) in the robot base frame,
// the controller's target and the reference generators' output.
#pragma once

#include <Eigen/Geometry>

namespace csef::robot {

struct CartesianPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< m, base frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< unit, base frame

  /// The pose of a rigid transform (its rotation part must be a rotation).
  static CartesianPose from_transform(const Eigen::Isometry3d& T) noexcept {
    CartesianPose p;
    p.position = T.translation();
    p.orientation = Eigen::Quaterniond(T.linear());
    p.orientation.normalize();
    return p;
  }
  Eigen::Isometry3d to_transform() const noexcept {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = orientation.normalized().toRotationMatrix();
    T.translation() = position;
    return T;
  }
  /// True when every coefficient is finite and the quaternion is not zero.
  bool finite() const noexcept {
    return position.allFinite() && orientation.coeffs().allFinite() &&
           orientation.squaredNorm() > 1e-12;
  }
};

}  // namespace csef::robot
