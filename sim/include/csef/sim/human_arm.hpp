// HumanArm: rigid-body dynamics of the 4-DoF upper limb (fields::UpperLimb4, the project's
// canonical joints) for the simulated human, with Winter's segment masses under gravity
// (docs/simulation.md, section 2). The kinematics equal UpperLimb4::fk exactly; the shoulder
// sits at a fixed pose in the world (the robot's base frame).
//
// The human is a compliant follower: its joint torques are a PD law toward its own intent
// posture plus its gravity load at the current posture, and the grasp force of the robot
// handle acts on its hand through the arm's Jacobian. The torques it produces are the
// model's effort measure; their time integral of squares is reported as an effort proxy,
// not a physiological quantity.
//
// Not thread-safe (KDL scratch space); KDL types stay in the source file.
#pragma once

#include <array>
#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/runtime/result.hpp"

namespace csef::sim {

using Vector4 = Eigen::Matrix<double, 4, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;

struct HumanArmOptions {
  double body_mass = 70.0;  ///< kg; segment masses are Winter's fractions of it
  /// Pose of the shoulder frame (x forward, y left, z up of the subject) in the world (m).
  Eigen::Isometry3d world_from_shoulder = Eigen::Isometry3d::Identity();
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< world frame, m/s^2
  /// Joint armature (kg m^2) added to M(q): keeps M positive definite at the Euler
  /// chain's gimbal lock (q2 = +-pi/2), where the rigid-body M alone is singular.
  double armature = 0.01;
  /// Compliant-follower gains around the intent posture (Nm/rad, Nm s/rad).
  double stiffness = 5.0;
  double damping = 1.5;
  /// The 2-DoF human (sim/sagittal_arm.hpp): abduction q1 and humeral rotation q3 locked at
  /// 0, so the arm moves in its sagittal plane by flexion q2 and the elbow q4 alone. The
  /// plant then integrates those two joints only; the locked joints' reactions are not
  /// muscle torques and stay out of the effort.
  bool planar = false;
};

class HumanArm {
 public:
  /// Fails with one line on non-positive masses or gains, or non-finite poses.
  static Result<HumanArm> create(const fields::UpperLimb4& arm, const HumanArmOptions& options);

  HumanArm(HumanArm&&) noexcept;
  HumanArm& operator=(HumanArm&&) noexcept;
  ~HumanArm();

  const HumanArmOptions& options() const noexcept;
  const fields::UpperLimb4& kinematics() const noexcept;

  /// M(q) (kg m^2, with the armature), C(q, dq) dq (Nm), g(q) (Nm). q in rad, dq in rad/s.
  Matrix4 mass(const Vector4& q) const noexcept;
  Vector4 coriolis(const Vector4& q, const Vector4& dq) const noexcept;
  Vector4 gravity(const Vector4& q) const noexcept;
  /// Hand (grasp point) position in the world (m) and its translational Jacobian (m/rad).
  Eigen::Vector3d hand_position(const Vector4& q) const noexcept;
  Eigen::Matrix<double, 3, 4> hand_jacobian(const Vector4& q) const noexcept;
  /// Both of the above from one KDL forward pass over the segment frames (the plant's tick).
  void hand_kinematics(const Vector4& q, Eigen::Vector3d& hand,
                       Eigen::Matrix<double, 3, 4>& j) const noexcept;
  /// Kinetic energy (J, with the armature) and gravitational potential energy (J).
  double kinetic_energy(const Vector4& q, const Vector4& dq) const noexcept;
  double potential_energy(const Vector4& q) const noexcept;
  /// The segments' centres of mass in the world (m): upper arm, forearm, hand.
  std::array<Eigen::Vector3d, 3> centres_of_mass(const Vector4& q) const noexcept;
  /// Segment masses (kg): upper arm, forearm, hand (Winter: 0.028, 0.016, 0.006 of body mass).
  std::array<double, 3> segment_masses() const noexcept;

  /// The follower's muscle torques (Nm): stiffness (q_intent - q) - damping dq + g(q).
  Vector4 muscle_torque(const Vector4& q, const Vector4& dq,
                        const Vector4& q_intent) const noexcept;
  /// ddq = M^-1 (tau_muscle + J^T f_hand - C dq - g) (rad/s^2); f_hand world frame (N).
  Vector4 acceleration(const Vector4& q, const Vector4& dq, const Vector4& tau_muscle,
                       const Eigen::Vector3d& f_hand) const noexcept;

 private:
  struct Impl;
  explicit HumanArm(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace csef::sim
