// PandaState: what the controller reads every tick, mirroring franka::RobotState (q, dq,
// O_T_EE, O_F_ext_hat_K) and the outputs of franka::Model (zeroJacobian, coriolis, mass) so
// that the libfranka adapter (robot/franka/) is a field-by-field copy.
#pragma once

#include <Eigen/Geometry>

#include "csef/robot/panda.hpp"

namespace csef::robot {

struct PandaState {
  Vector7d q = Vector7d::Zero();   ///< joint positions (rad)
  Vector7d dq = Vector7d::Zero();  ///< joint velocities (rad/s)
  /// End-effector pose in the robot base frame (m), franka::RobotState::O_T_EE.
  Eigen::Isometry3d O_T_EE = Eigen::Isometry3d::Identity();
  /// Base-frame Jacobian of the end effector, rows [v; w] (m/rad, rad/rad),
  /// franka::Model::zeroJacobian(franka::Frame::kEndEffector, ...).
  Jacobian zero_jacobian = Jacobian::Zero();
  /// Coriolis and centrifugal torques C(q, dq) dq (Nm), franka::Model::coriolis.
  Vector7d coriolis = Vector7d::Zero();
  /// Joint-space inertia M(q) (kg m^2), franka::Model::mass; read only when has_mass.
  Matrix7d mass = Matrix7d::Identity();
  bool has_mass = false;
  /// Estimated external wrench on the end effector in the base frame, [f; m] (N, Nm),
  /// franka::RobotState::O_F_ext_hat_K; read only when has_external_wrench.
  Eigen::Matrix<double, 6, 1> external_wrench = Eigen::Matrix<double, 6, 1>::Zero();
  bool has_external_wrench = false;
};

}  // namespace csef::robot
