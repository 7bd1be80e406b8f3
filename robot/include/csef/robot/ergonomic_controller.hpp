// ErgonomicController<Model>: the field-driven robot controller of the CSEF paper's online
// execution (section IV, Fig. "framework"): every tick it takes the measured robot state and
// the measured human posture and
//   1. steps the online planner on the baked CSEF (field lookup + one Case 2 potential step,
//      or Case 1 without a target) to the next reference posture q_ref;
//   2. maps q_ref through the human model's forward kinematics to the hand reference p_H^d;
//   3. maps p_H^d through HandToRobot to the end-effector reference (eq. before (12));
//   4. runs the Cartesian impedance law toward it.
// All four are noexcept and allocation-free. Templated on the human model (any
// fields::KinematicModel; the library compiles it for every registered one) like the planner.
//
//   auto c = robot::ErgonomicController<fields::UpperLimb4>::create(grid, arm, options);
//   c->start(panda_state, q_human);     // calibrates the contact (grasp as it is now)
//   c->set_human_target(q_d);           // optional: Case 2 (else Case 1)
//   loop: auto out = c->update(panda_state, q_human);   // send out.control.tau
#pragma once

#include <cmath>
#include <string>

#include "csef/planner/arm.hpp"
#include "csef/planner/online.hpp"
#include "csef/robot/cartesian_impedance.hpp"
#include "csef/robot/hand_to_robot.hpp"
#include "csef/runtime/grid.hpp"
#include "csef/runtime/result.hpp"

namespace csef::robot {

struct ErgonomicOptions {
  ImpedanceOptions impedance;
  /// The online planner's options. Its step is per control tick: the default 0.001 rad per
  /// 1 ms tick is 1 rad/s, the planner's default time-parametrisation speed (docs/planner.md).
  planner::OnlineOptions online = default_online();
  /// Shoulder frame in the robot base frame and the contact transform (hand_to_robot.hpp).
  HandToRobot mapping;
  /// start() recomputes the contact transform from the measured hand and end effector, so the
  /// first reference is the current pose; false keeps mapping.contact().
  bool calibrate_contact_at_start = true;
  /// The planner and the reference are updated every this many ticks (>= 1); the impedance
  /// law runs every tick.
  int planner_period_ticks = 1;
  /// How far (rad, joint-space norm) the reference may lead the measured human posture. 0:
  /// every step starts from the measured posture, as the online planner is defined, so the
  /// reference leads by one step. > 0: the step starts from the last reference, pulled back
  /// to within this distance of the measured posture, so the reference runs up to this far
  /// ahead and the impedance law guides a human who does not move by themselves.
  double max_lead_rad = 0.0;

  static planner::OnlineOptions default_online() {
    planner::OnlineOptions o;
    o.potential.step = 0.001;
    return o;
  }
};

template <fields::KinematicModel Model>
class ErgonomicController {
 public:
  static constexpr int D = Model::kDof;
  using Joints = typename Model::Joints;
  using Task = typename Model::Task;
  using Planner = planner::OnlinePlanner<Model>;

  struct Output {
    ControlOutput control;               ///< torques (Nm, without gravity) and status
    typename Planner::Step step;         ///< q_ref (rad), planner status, f_e at the measured q
    Task hand_reference = Task::Zero();  ///< FK(q_ref) (m, shoulder frame)
    CartesianPose robot_reference;       ///< commanded end-effector target (base frame)
  };

  /// The field and the model must outlive the controller (the planner keeps a reference to
  /// the field). Errors name the bad option. Not real-time.
  static Result<ErgonomicController> create(const runtime::Grid<D>& field, const Model& arm,
                                            const ErgonomicOptions& options = {}) {
    if (options.planner_period_ticks < 1) {
      return make_error("ergonomic controller: planner_period_ticks must be >= 1");
    }
    if (!(options.max_lead_rad >= 0.0) || !std::isfinite(options.max_lead_rad)) {
      return make_error("ergonomic controller: max_lead_rad must be finite and >= 0 (rad)");
    }
    auto imp = CartesianImpedanceController::create(options.impedance);
    if (!imp) return with_context("ergonomic controller", imp);
    auto op = Planner::create(field, arm, options.online);
    if (!op) return with_context("ergonomic controller", op);
    return ErgonomicController(std::move(*imp), std::move(*op), arm, options);
  }

  /// Starts the impedance controller at the current pose and, when calibrate_contact_at_start,
  /// fixes the contact so that the measured hand maps to the measured end effector. A
  /// non-finite human posture keeps the configured contact.
  void start(const PandaState& state, const Joints& q_human) noexcept {
    impedance_.start(state);
    if (options_.calibrate_contact_at_start && q_human.allFinite() &&
        state.O_T_EE.matrix().allFinite()) {
      mapping_ = HandToRobot::calibrate(mapping_.base_T_shoulder(),
                                        hand_point(arm_.fk(q_human)), state.O_T_EE);
    }
    ticks_ = 0;
    has_last_q_ref_ = false;
    last_ = Output{};
    last_.robot_reference = impedance_.commanded_target();
    if (q_human.allFinite()) last_.hand_reference = arm_.fk(q_human);
  }

  /// Case 2: the target posture q_d (rad, clamped to the limits); false when not finite.
  bool set_human_target(const Joints& q_d) noexcept { return planner_.set_target(q_d); }
  /// Back to Case 1 (gradient flow toward Omega).
  void clear_human_target() noexcept { planner_.clear_target(); }

  /// One tick: planner step (every planner_period_ticks; its f_e and distance are those of
  /// the posture it stepped from), reference, impedance law. noexcept,
  /// no allocation. A non-finite human posture (planner status InvalidInput) keeps the last
  /// end-effector reference.
  Output update(const PandaState& state, const Joints& q_human) noexcept {
    Output out = last_;
    if (impedance_.started() && ticks_ % options_.planner_period_ticks == 0) {
      out.step = planner_.step(planning_base(q_human));
      // A non-finite human posture keeps the last end-effector reference (the current pose
      // right after start()), not the planner's fallback posture.
      if (out.step.status != planner::OnlineStatus::InvalidInput) {
        out.hand_reference = arm_.fk(out.step.q_ref);
        out.robot_reference = mapping_.reference(out.hand_reference);
        impedance_.set_target(out.robot_reference);
        last_q_ref_ = out.step.q_ref;
        has_last_q_ref_ = true;
      }
    }
    ++ticks_;
    out.control = impedance_.update(state);
    last_ = out;
    return out;
  }

  CartesianImpedanceController& impedance() noexcept { return impedance_; }
  const CartesianImpedanceController& impedance() const noexcept { return impedance_; }
  Planner& online_planner() noexcept { return planner_; }
  const HandToRobot& mapping() const noexcept { return mapping_; }
  const Model& arm() const noexcept { return arm_; }

 private:
  ErgonomicController(CartesianImpedanceController imp, Planner op, const Model& arm,
                      const ErgonomicOptions& o)
      : impedance_(std::move(imp)),
        planner_(std::move(op)),
        arm_(arm),
        mapping_(o.mapping),
        options_(o) {}

  /// The posture the planner steps from: the measured one, or with a lead the last
  /// reference pulled back to within max_lead_rad of it.
  Joints planning_base(const Joints& q_human) const noexcept {
    if (!(options_.max_lead_rad > 0.0) || !has_last_q_ref_ || !q_human.allFinite()) {
      return q_human;
    }
    const Joints lead = last_q_ref_ - q_human;
    const double n = lead.norm();
    if (n <= options_.max_lead_rad) return last_q_ref_;
    return q_human + (options_.max_lead_rad / n) * lead;
  }

  static Eigen::Vector3d hand_point(const Eigen::Vector3d& p) noexcept { return p; }
  static Eigen::Vector3d hand_point(const Eigen::Vector2d& p) noexcept {
    return Eigen::Vector3d(p.x(), p.y(), 0.0);
  }

  CartesianImpedanceController impedance_;
  Planner planner_;
  Model arm_;
  HandToRobot mapping_;
  ErgonomicOptions options_;
  long ticks_ = 0;
  Joints last_q_ref_ = Joints::Zero();
  bool has_last_q_ref_ = false;
  Output last_;
};

}  // namespace csef::robot
