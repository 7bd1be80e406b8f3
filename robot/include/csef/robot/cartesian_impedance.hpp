// CartesianImpedanceController: the Panda's Cartesian impedance law of the CSEF paper's
// section IV-C (eqs. (12)-(13)) with the interface of a libfranka torque callback: the
// measured state in, the 7 joint torques without gravity out (the robot adds gravity).
//
//   tau = J^T (K e + D e_dot) + N^T tau_0 + C dq,   then rate-limited and clamped,
//
// e = [p_d - p; R (q^-1 q_d).vec] (base frame, hemisphere flipped), e_dot = v_d - J dq,
// D = 2 zeta sqrt(Lambda K) by the factorisation design with Lambda = (J M^-1 J^T)^-1 (or
// 2 zeta sqrt(K) per axis), N^T the dynamically consistent nullspace projector and tau_0 a
// joint spring-damper toward a rest posture. docs/robot.md has the law, every default with
// its source, and the real-time contract.
//
//   auto c = robot::CartesianImpedanceController::create({});   // not real-time
//   c->start(state);                      // target := current pose, stiffness ramp starts
//   loop: c->set_target(pose);            // noexcept
//         auto out = c->update(state);    // noexcept, no allocation; send out.tau
#pragma once

#include "csef/robot/cartesian_pose.hpp"
#include "csef/robot/panda.hpp"
#include "csef/robot/panda_state.hpp"
#include "csef/runtime/result.hpp"

namespace csef::robot {

/// How the task-space damping is made from the stiffness.
enum class DampingDesign {
  /// D = Lambda^1/2 zeta K^1/2 + K^1/2 zeta Lambda^1/2 with Lambda = (J M^-1 J^T)^-1 (the
  /// factorisation design): 2 zeta sqrt(Lambda K) when Lambda and K commute. Needs the mass
  /// matrix; without it (PandaState::has_mass false) the controller uses UnitMass.
  TaskInertia = 0,
  /// D = 2 zeta sqrt(K) per axis, as in Franka's examples (critical only for unit mass).
  UnitMass = 1,
};

struct ImpedanceOptions {
  /// Translational stiffness (N/m): 200 as franka_ros's cartesian_impedance_example_controller
  /// (libfranka's cartesian_impedance_control example uses 150).
  double translational_stiffness = 200.0;
  /// Rotational stiffness (Nm/rad), as both Franka examples. It acts on the quaternion
  /// error sin(theta/2) axis, so on small angles as K/2 per rad (Franka's convention).
  double rotational_stiffness = 10.0;
  double damping_ratio = 1.0;  ///< zeta (1: critical), > 0
  DampingDesign damping = DampingDesign::TaskInertia;
  /// Nullspace joint stiffness toward the rest posture (Nm/rad), franka_ros's 20; its
  /// damping is 2 sqrt(k) (Nm s/rad). 0 switches the nullspace term off.
  double nullspace_stiffness = 20.0;
  /// The rest posture of the nullspace term (rad); rest_from_start: the posture at start().
  Vector7d rest_posture = Vector7d::Zero();
  bool rest_from_start = true;
  /// First-order filter factor per tick of target, stiffness, damping ratio and nullspace
  /// stiffness toward their commands (franka_ros: 0.005, a time constant of ~0.2 s at 1 kHz);
  /// orientation by slerp with the same factor. In (0, 1].
  double filter = 0.005;
  /// Stiffness ramp at start (s): the applied stiffness (and the damping made from it) rises
  /// linearly from 0 to the filtered one over this time after start(). 0: no ramp.
  double ramp_time = 0.5;
  double period = kPandaControlPeriod;  ///< control period (s), > 0
  /// Torque-rate limit (Nm/s): 1000 (Franka's limit) is 1 Nm per 1 ms tick, franka_ros's
  /// saturateTorqueRate step.
  double max_torque_rate = kPandaTauRateMax;
  /// Per-joint torque limit (Nm), Franka's 87/12 Nm.
  Vector7d max_torque = to_vector7(kPandaTauMax);
  /// Guard of Lambda = (J M^-1 J^T)^-1: eigenvalues of J M^-1 J^T below this floor (1/kg,
  /// 1/(kg m^2)) are raised to it, so Lambda's eigenvalues stay <= 1 / floor near
  /// singularities. Also the floor that keeps the dynamically consistent inverse finite.
  double inertia_eigenvalue_floor = 1e-2;
  /// Damping lambda of the pseudoinverse J^T (J J^T + lambda^2 I)^-1 of the projector used
  /// without a mass matrix (franka_ros's pseudoInverse: 0.2).
  double pseudoinverse_damping = 0.2;
  /// Joint damping (Nm s/rad) of the safe torque -d dq answered to a non-finite input.
  double safe_joint_damping = 5.0;
  /// Add the filtered target's velocity v_d to e_dot (eq. (12)'s x_dot_d); false: e_dot = -J dq
  /// as in Franka's examples.
  bool target_velocity_feedforward = true;
};

enum class ControlStatus {
  Ok = 0,              ///< the law, within the torque and rate limits
  Ramping = 1,         ///< the stiffness ramp after start() is still running
  Saturated = 2,       ///< the rate limit or the torque clamp changed the torque
  NonFiniteInput = 3,  ///< NaN/inf in the state: tau is the rate-limited -d dq (0 if dq is bad)
  NotStarted = 4,      ///< update() before start(): tau is 0
};

/// Stable snake_case name ("ok", "ramping", "saturated", "non_finite_input", "not_started").
constexpr const char* to_string(ControlStatus s) noexcept {
  switch (s) {
    case ControlStatus::Ok:
      return "ok";
    case ControlStatus::Ramping:
      return "ramping";
    case ControlStatus::Saturated:
      return "saturated";
    case ControlStatus::NonFiniteInput:
      return "non_finite_input";
    case ControlStatus::NotStarted:
      return "not_started";
  }
  return "unknown";
}

struct ControlOutput {
  /// Commanded joint torques without gravity (Nm), always finite, |tau_i| <= max_torque_i and
  /// |tau_i - previous tau_i| <= max_torque_rate * period.
  Vector7d tau = Vector7d::Zero();
  ControlStatus status = ControlStatus::NotStarted;
  /// Pose error e = [p_d - p (m); orientation error (sin(theta/2) axis, base frame)].
  Vector6d error = Vector6d::Zero();
  /// Task wrench K e + D e_dot before the joint mapping, [f; m] (N, Nm).
  Vector6d wrench = Vector6d::Zero();
  double ramp = 0.0;          ///< applied fraction of the filtered stiffness, [0, 1]
  bool task_inertia = false;  ///< the damping and projector used Lambda (mass matrix given)
  bool rate_limited = false;  ///< the torque-rate limit was active on some joint
  bool clamped = false;       ///< the torque clamp was active on some joint
};

class CartesianImpedanceController {
 public:
  /// Validates the options (one line naming the bad one). Not real-time.
  static Result<CartesianImpedanceController> create(const ImpedanceOptions& options = {});

  /// Target := the current pose, filters set to their commands, the stiffness ramp and the
  /// torque-rate limiter (from tau = 0) restart, the rest posture := q when rest_from_start.
  /// A state with NaN/inf leaves the controller not started.
  void start(const PandaState& state) noexcept;
  bool started() const noexcept { return started_; }

  /// The commanded target (base frame); false (unchanged) when not finite. The filtered
  /// target follows it with the filter factor per tick.
  bool set_target(const CartesianPose& target) noexcept;
  /// Commanded stiffness (N/m, Nm/rad, > 0 and finite, else false and unchanged).
  bool set_stiffness(double translational, double rotational) noexcept;
  /// Commanded damping ratio (> 0 and finite, else false).
  bool set_damping_ratio(double zeta) noexcept;
  /// Commanded nullspace stiffness (Nm/rad, >= 0) and rest posture (rad, finite).
  bool set_nullspace(double stiffness, const Vector7d& rest_posture) noexcept;

  /// One tick. noexcept, no allocation.
  ControlOutput update(const PandaState& state) noexcept;

  const CartesianPose& commanded_target() const noexcept { return target_cmd_; }
  const CartesianPose& filtered_target() const noexcept { return target_; }
  /// The filtered stiffness diagonal (N/m x3, Nm/rad x3), before the ramp.
  const Vector6d& stiffness() const noexcept { return k_; }
  double damping_ratio() const noexcept { return zeta_; }
  double nullspace_stiffness() const noexcept { return k_ns_; }
  const Vector7d& rest_posture() const noexcept { return q_rest_; }
  const Vector7d& last_torque() const noexcept { return tau_prev_; }
  const ImpedanceOptions& options() const noexcept { return options_; }

 private:
  explicit CartesianImpedanceController(const ImpedanceOptions& o) noexcept;
  ControlOutput finish(const Vector7d& tau, ControlOutput out) noexcept;
  /// -safe_joint_damping dq, or 0 when that is not finite.
  Vector7d safe_torque(const Vector7d& dq) const noexcept;

  ImpedanceOptions options_;
  bool started_ = false;
  long ticks_ = 0;  ///< ticks since start(), for the ramp
  CartesianPose target_cmd_, target_, target_prev_;
  Vector6d k_cmd_ = Vector6d::Zero(), k_ = Vector6d::Zero();
  double zeta_cmd_ = 1.0, zeta_ = 1.0;
  double k_ns_cmd_ = 0.0, k_ns_ = 0.0;
  Vector7d q_rest_ = Vector7d::Zero();
  Vector7d tau_prev_ = Vector7d::Zero();
};

}  // namespace csef::robot
