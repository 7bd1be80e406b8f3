// PandaModel: rigid-body dynamics of the Franka Emika Panda through Orocos KDL, for the
// closed-loop simulation (docs/simulation.md, section 1).
//
// The chain follows Franka's modified (Craig) DH table; the link masses, centres of mass
// and inertias and the joint friction model are the identified ones of Gaz et al. 2019
// (docs/simulation.md, section 1). Every one of those facts is csef::robot's
// (panda.hpp, panda_dh.hpp, panda_inertia.hpp, panda_friction.hpp): this model only turns
// them into a KDL chain. KDL types stay in the source file: this header is Eigen only.
//
// Not thread-safe: the KDL solvers keep scratch space, so one model serves one thread.
// Every call allocates nothing after create() (KDL's scratch arrays are sized there).
#pragma once

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "csef/robot/panda.hpp"
#include "csef/robot/panda_friction.hpp"
#include "csef/robot/panda_inertia.hpp"
#include "csef/runtime/result.hpp"

namespace csef::sim {

// The simulation's names for csef::robot's Panda types (the same types).
inline constexpr int kPandaJoints = robot::kPandaDof;
using Vector7 = robot::Vector7d;
using Matrix7 = robot::Matrix7d;
using Jacobian6x7 = robot::Jacobian;

/// What hangs on the flange, and where the controlled end-effector frame is.
struct PandaModelOptions {
  /// Add the Franka Hand's load (panda_link_inertia(8): 0.73 kg, Franka's documented
  /// end-effector parameters) to link 7; off models the bare flange.
  bool with_hand = true;
  /// Flange-to-end-effector transform F_T_EE (m, rad). Default: the Franka Hand's TCP,
  /// robot::kPandaHandTcpOffset (0.1034 m) along the flange z axis and rotated
  /// robot::kPandaHandTcpYaw (-pi/4) about it (Franka's documentation).
  Eigen::Isometry3d flange_to_ee = default_flange_to_ee();
  /// Gravity in the base frame (m/s^2).
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);

  static Eigen::Isometry3d default_flange_to_ee();
};

/// The Panda's inertial parameters of one body (csef::robot, Gaz et al. 2019).
using LinkInertia = robot::PandaLinkInertia;
/// Link i = 1..7 and the Franka Hand (i = 8); csef::robot's.
using robot::panda_link_inertia;
/// Gaz et al. 2019's joint friction (Nm); csef::robot's.
using robot::panda_friction;

class PandaModel {
 public:
  /// Builds the KDL chain; fails with one line on a non-finite option.
  static Result<PandaModel> create(const PandaModelOptions& options = {});

  PandaModel(PandaModel&&) noexcept;
  PandaModel& operator=(PandaModel&&) noexcept;
  ~PandaModel();

  const PandaModelOptions& options() const noexcept;

  /// Joint-space inertia M(q) (kg m^2, symmetric positive definite). q in rad.
  Matrix7 mass(const Vector7& q) const noexcept;
  /// Coriolis and centrifugal torques C(q, dq) dq (Nm); dq in rad/s.
  Vector7 coriolis(const Vector7& q, const Vector7& dq) const noexcept;
  /// Gravity torques g(q) (Nm): the torques that hold the arm still.
  Vector7 gravity(const Vector7& q) const noexcept;

  /// Base-to-flange pose O_T_F (m).
  Eigen::Isometry3d flange_pose(const Vector7& q) const noexcept;
  /// Base-to-end-effector pose O_T_EE = O_T_F F_T_EE (m).
  Eigen::Isometry3d ee_pose(const Vector7& q) const noexcept;
  /// Zero Jacobian of the end-effector, base frame, rows [v; w] (m/rad; 1).
  Jacobian6x7 zero_jacobian(const Vector7& q) const noexcept;
  /// O_T_EE and the zero Jacobian together from one KDL forward pass over the segment
  /// frames (the Jacobian's columns [z_i x (p_ee - o_i); z_i] assembled from them): what
  /// ee_pose() and zero_jacobian() give, at about half their joint cost (the plant's tick).
  void ee_kinematics(const Vector7& q, Eigen::Isometry3d& ee, Jacobian6x7& j) const noexcept;
  /// Pose of the frame of link i = 1..7 (Craig frame i, after joint i) in the base frame.
  Eigen::Isometry3d link_pose(const Vector7& q, int link) const noexcept;

  /// Kinetic energy 0.5 dq^T M(q) dq (J) and potential energy -sum m_i g . c_i(q) (J).
  double kinetic_energy(const Vector7& q, const Vector7& dq) const noexcept;
  double potential_energy(const Vector7& q) const noexcept;

  /// Forward dynamics ddq = M^-1 (tau - C dq - g) (rad/s^2) for the applied joint torques
  /// tau (Nm, friction and interaction already included).
  Vector7 acceleration(const Vector7& q, const Vector7& dq, const Vector7& tau) const noexcept;

 private:
  struct Impl;
  explicit PandaModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace csef::sim
