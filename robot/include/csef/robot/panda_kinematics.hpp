// Closed-form Panda forward kinematics and zero Jacobian from Franka's modified (Craig) DH
// table (docs/robot.md, "Panda kinematics"): the reference the tests and the simulation's
// rigid-body model are checked against. Not the robot's own model: on a real Panda the
// controller reads O_T_EE and the Jacobian from libfranka.
#pragma once

#include <Eigen/Geometry>

#include "csef/robot/panda.hpp"
#include "csef/robot/panda_dh.hpp"

namespace csef::robot {

/// The flange frame in the base frame for joint positions q (rad). At q = 0 the flange is at
/// (0.088, 0, 0.926) m.
Eigen::Isometry3d panda_flange(const Vector7d& q) noexcept;
/// The end-effector frame O_T_EE = flange * F_T_EE (F_T_EE: the end effector in the flange
/// frame; identity: the flange itself).
Eigen::Isometry3d panda_forward(
    const Vector7d& q, const Eigen::Isometry3d& F_T_EE = Eigen::Isometry3d::Identity()) noexcept;
/// The Franka Hand's F_T_EE: 0.1034 m along z, turned -pi/4 about z.
Eigen::Isometry3d panda_hand_transform() noexcept;
/// The geometric Jacobian at the end effector, base frame, rows [v; w] (m/rad, rad/rad), as
/// franka::Model::zeroJacobian.
Jacobian panda_zero_jacobian(
    const Vector7d& q, const Eigen::Isometry3d& F_T_EE = Eigen::Isometry3d::Identity()) noexcept;

}  // namespace csef::robot
