// HandToRobot: the unimanual reference generation of the CSEF paper's section IV-C ("direct
// unimanual interaction"): the robot end effector is rigidly coupled to the human hand, so
// its reference pose follows from the human hand reference p_H^d through two fixed
// transforms (both configurable):
//   base_T_shoulder  the human's shoulder frame (the fields' model frame: x forward, y left,
//                    z up; docs/conventions.md) in the robot base frame;
//   contact (T_R^H)  the robot end-effector frame in a hand frame at p_H whose axes are the
//                    shoulder frame's (the 2-/4-DoF hand is a point, it has no orientation).
//   O_T_EE^d = base_T_shoulder * Translation(p_H^d) * contact
// The orientation therefore stays constant (the paper's "remain unchanged").
#pragma once

#include <Eigen/Geometry>

#include "csef/robot/cartesian_pose.hpp"

namespace csef::robot {

class HandToRobot {
 public:
  HandToRobot() = default;
  HandToRobot(const Eigen::Isometry3d& base_T_shoulder, const Eigen::Isometry3d& contact) noexcept
      : base_T_shoulder_(base_T_shoulder), contact_(contact) {}

  /// The contact transform that maps the measured hand point p_hand (m, shoulder frame) to
  /// the measured end-effector pose O_T_EE (base frame): the grasp as it is at start.
  static HandToRobot calibrate(const Eigen::Isometry3d& base_T_shoulder,
                               const Eigen::Vector3d& p_hand,
                               const Eigen::Isometry3d& O_T_EE) noexcept {
    const Eigen::Isometry3d contact =
        Eigen::Translation3d(-p_hand) * base_T_shoulder.inverse(Eigen::Isometry) * O_T_EE;
    return HandToRobot(base_T_shoulder, contact);
  }

  /// The robot end-effector reference (base frame) for the hand reference p_hand (m,
  /// shoulder frame). noexcept, no allocation.
  CartesianPose reference(const Eigen::Vector3d& p_hand) const noexcept {
    return CartesianPose::from_transform(base_T_shoulder_ * Eigen::Translation3d(p_hand) *
                                         contact_);
  }
  /// The planar arm's hand (x, y) lies in the shoulder frame's plane z = 0.
  CartesianPose reference(const Eigen::Vector2d& p_hand) const noexcept {
    return reference(Eigen::Vector3d(p_hand.x(), p_hand.y(), 0.0));
  }

  const Eigen::Isometry3d& base_T_shoulder() const noexcept { return base_T_shoulder_; }
  const Eigen::Isometry3d& contact() const noexcept { return contact_; }

 private:
  Eigen::Isometry3d base_T_shoulder_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d contact_ = Eigen::Isometry3d::Identity();
};

}  // namespace csef::robot
