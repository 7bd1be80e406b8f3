// ObjectFrameReference: the bimanual reference generation of the CSEF paper's section IV-C
// ("bimanual object manipulation"). At the start the human wrists p_l, p_r and the two robot
// end effectors x_{R_l}^0, x_{R_r}^0 (all in one common frame, m) define the object frame:
//   origin W0 = (p_l + p_r) / 2;  Y = (p_r - p_l) / |p_r - p_l|  (left to right wrist);
//   X in the plane through W0 and the two end effectors, orthogonal to Y, pointing toward the
//     end effectors' midpoint (X ~ n x Y with n the plane's normal);  Z = X x Y (right
//     handed; the plane's normal when Y lies in the plane);
//   v_{R_i} = p_{R_i}^0 - W0, the fixed vectors from the object to each end effector.
// At a time T, for the hand references p_l^d, p_r^d: W^T = their midpoint, R_0^T the
// smallest rotation taking Y to the new left-to-right direction, and
//   p_{R_i}^T = W^T + R_0^T v_{R_i},   R_{R_i}^T = R_0^T R_{R_i}^0.
#pragma once

#include <Eigen/Geometry>

#include "csef/robot/cartesian_pose.hpp"
#include "csef/runtime/result.hpp"

namespace csef::robot {

class ObjectFrameReference {
 public:
  struct Pair {
    CartesianPose left, right;  ///< end-effector references, common frame
    Eigen::Isometry3d object;   ///< the object frame W^T (axes R_0^T times the initial ones)
    bool ok = false;            ///< false: non-finite or coincident wrists; the previous kept
  };

  /// Errors: non-finite input, wrists closer than 1 mm, or the plane through W0 and the two
  /// end effectors degenerate (collinear, or its normal along Y).
  static Result<ObjectFrameReference> create(const Eigen::Vector3d& wrist_left,
                                             const Eigen::Vector3d& wrist_right,
                                             const Eigen::Isometry3d& ee_left,
                                             const Eigen::Isometry3d& ee_right);

  /// The references for the wrist references (m, common frame). noexcept, no allocation.
  Pair reference(const Eigen::Vector3d& wrist_left, const Eigen::Vector3d& wrist_right) noexcept;

  /// The initial object frame W0 (rotation columns X, Y, Z).
  const Eigen::Isometry3d& initial_frame() const noexcept { return w0_; }
  const Eigen::Vector3d& v_left() const noexcept { return v_l_; }
  const Eigen::Vector3d& v_right() const noexcept { return v_r_; }

 private:
  ObjectFrameReference() = default;
  Eigen::Isometry3d w0_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d y0_ = Eigen::Vector3d::UnitY();
  Eigen::Vector3d v_l_ = Eigen::Vector3d::Zero(), v_r_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond r_l0_ = Eigen::Quaterniond::Identity(), r_r0_ = Eigen::Quaterniond::Identity();
  Pair last_;
};

}  // namespace csef::robot
