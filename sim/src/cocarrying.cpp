// One co-carrying trial (cocarrying.hpp): plan both arms, the object-frame references, two
// impedance controllers on the co-carrying plant, the per-arm measures.
#include "csef/sim/cocarrying.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "csef/fields/rula_score.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/planner/closest_ik.hpp"
#include "csef/planner/ptp_planner.hpp"
#include "csef/robot/object_frame.hpp"
#include "csef/sim/human_muscles.hpp"
#include "plan_sampler.hpp"

namespace csef::sim {
namespace {

// Co-carrying is defined for the 4-DoF upper limb only (check_solvers says so otherwise).
const fields::UpperLimb4* upper_limb(const fields::TsefSolver& ik) {
  return fields::model_as<fields::UpperLimb4>(ik.definition().model);
}

Eigen::Vector3d shoulder_of(const fields::TsefSolver& ik) {
  const fields::TaskVector& p0 = ik.definition().p0;
  return p0.size() == 3 ? Eigen::Vector3d(p0) : Eigen::Vector3d::Zero();
}

// The planned posture at plan time t (s), linear between time stamps, held outside; `k` is
// the caller's cursor (t never decreases).
std::string check_solvers(const fields::TsefSolver& l, const fields::TsefSolver& r) {
  const fields::UpperLimb4* al = upper_limb(l);
  const fields::UpperLimb4* ar = upper_limb(r);
  if (!al || !ar) return "co-carrying needs the 4-DoF upper limb on both arms";
  if (al->side() != fields::Side::Left || ar->side() != fields::Side::Right)
    return "co-carrying: the left and right arm definitions are swapped";
  if (l.definition().p0.size() != 3 || r.definition().p0.size() != 3)
    return "co-carrying: each arm's shoulder p0 needs 3 entries";
  return {};
}

}  // namespace

Result<std::array<Vector4, 2>> cocarrying_start(const fields::TsefSolver& left,
                                                const fields::TsefSolver& right,
                                                const Eigen::Vector3d& center, double width,
                                                double tilt, double turn, const Vector4& hint) {
  if (std::string e = check_solvers(left, right); !e.empty()) return make_error(e);
  if (!center.allFinite() || !(width > 0.0) || !std::isfinite(width) || !std::isfinite(tilt) ||
      !std::isfinite(turn) || !hint.allFinite())
    return make_error("co-carrying start: center, width > 0, tilt, turn and q must be finite");
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  const Eigen::Vector3d half = rot * Eigen::Vector3d(0.0, 0.5 * width, 0.0);  // y: left
  std::array<Vector4, 2> q;
  const fields::TsefSolver* ik[2] = {&left, &right};
  const Eigen::Vector3d hands[2] = {center + half, center - half};
  for (int i = 0; i < 2; ++i) {
    const planner::ClosestIk<fields::UpperLimb4> solve(*upper_limb(*ik[i]), 256);
    const planner::IkChoice<4> c = solve(hands[i] - shoulder_of(*ik[i]), hint);
    if (!c.found)
      return make_error(std::string("co-carrying start: the ") + (i == 0 ? "left" : "right") +
                        " hand cannot reach its handle within the joint limits");
    q[static_cast<std::size_t>(i)] = c.q;
  }
  return q;
}

Result<CocarryingResult> run_cocarrying_trial(const runtime::Grid<4>& left_field,
                                              const fields::TsefSolver& left_ik,
                                              const runtime::Grid<4>& right_field,
                                              const fields::TsefSolver& right_ik,
                                              const CocarryingSpec& spec, Method method) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (std::string e = check_solvers(left_ik, right_ik); !e.empty())
    return make_error(spec.name + ": " + e);
  if (method != Method::Csef && method != Method::Ptp)
    return make_error(spec.name + ": co-carrying runs the csef and ptp methods only");
  if (!(spec.object_depth > 0.0) || !std::isfinite(spec.object_depth))
    return make_error(spec.name + ": the object depth must be > 0 m");
  const fields::UpperLimb4* arms[2] = {upper_limb(left_ik), upper_limb(right_ik)};
  const runtime::Grid<4>* fields_[2] = {&left_field, &right_field};
  const Eigen::Vector3d p0[2] = {shoulder_of(left_ik), shoulder_of(right_ik)};
  const Vector4 q0[2] = {spec.q_start_left, spec.q_start_right};
  const Eigen::Vector3d targets[2] = {spec.target_left, spec.target_right};

  CocarryingResult r;
  for (int i = 0; i < 2; ++i) {
    TrialSummary& s = r.arm[static_cast<std::size_t>(i)].summary;
    s.name = spec.name + (i == 0 ? "_left" : "_right");
    s.subject = spec.subject;
    s.method = method;
  }

  // 1. The plans of both arms (task frame = torso frame).
  std::array<planner::Plan, 2> plans;
  if (method == Method::Csef) {
    planner::BimanualPlan bp =
        planner::plan_bimanual(left_field, left_ik, right_field, right_ik, q0[0], q0[1], targets[0],
                               targets[1], spec.bimanual);
    r.plan_status = planner::to_string(bp.status);
    if (bp.left.size() < 1) return make_error(spec.name + ": csef bimanual planner: " + bp.message);
    r.d_task = bp.d_task;
    for (double c : bp.coupling_error)
      r.max_planned_coupling_error = std::max(r.max_planned_coupling_error, c);
    plans[0] = std::move(bp.left);
    plans[1] = std::move(bp.right);
  } else {
    // One duration for both hands, so both lines share the minimum-jerk phase.
    planner::PtpOptions po = spec.ptp;
    double duration = po.min_duration;
    for (int i = 0; i < 2; ++i)
      duration =
          std::max(duration, 15.0 / 8.0 * (targets[i] - (p0[i] + arms[i]->fk(q0[i]))).norm() /
                                 po.max_hand_speed);
    po.min_duration = duration;
    for (int i = 0; i < 2; ++i) {
      plans[static_cast<std::size_t>(i)] =
          planner::plan_ptp(*fields_[i], *arms[i], p0[i], q0[i], targets[i], po);
      if (plans[static_cast<std::size_t>(i)].size() < 1)
        return make_error(spec.name +
                          ": ptp planner: " + plans[static_cast<std::size_t>(i)].message);
    }
    r.plan_status = planner::to_string(plans[0].status);
    if (plans[1].status != plans[0].status)
      r.plan_status += std::string("/") + planner::to_string(plans[1].status);
    r.d_task = ((p0[1] + arms[1]->fk(q0[1])) - (p0[0] + arms[0]->fk(q0[0]))).norm();
    const std::size_t n = std::min(plans[0].size(), plans[1].size());
    for (std::size_t k = 0; k < n; ++k)
      r.max_planned_coupling_error = std::max(
          r.max_planned_coupling_error,
          std::abs((Eigen::Vector3d(plans[1].hand[k]) - Eigen::Vector3d(plans[0].hand[k])).norm() -
                   r.d_task));
  }
  // Both arms' plans timed by the design's rule with one factor, so they stay in step.
  std::vector<HandPath> paths(2);
  for (int i = 0; i < 2; ++i) {
    TrialResult& tr = r.arm[static_cast<std::size_t>(i)];
    const planner::Plan& plan = plans[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < plan.size(); ++k) {
      tr.plan.push_back(plan.q[k].head<4>());
      tr.plan_time.push_back(plan.time.size() == plan.size() ? plan.time[k] : 0.0);
      paths[static_cast<std::size_t>(i)].hand.push_back(p0[i] + arms[i]->fk(tr.plan.back()));
    }
    paths[static_cast<std::size_t>(i)].time = &tr.plan_time;
    tr.summary.plan_status = planner::to_string(plan.status);
  }
  const PlanTiming timing = plan_timing(paths, spec.design);
  const double plan_duration = timing.duration;
  for (TrialResult& tr : r.arm) {
    for (double& t : tr.plan_time) t *= timing.scale;
    tr.summary.plan_duration = plan_duration;
  }

  // 2. The world: the subject's arms, the object, the two Pandas at their grasps.
  Eigen::Isometry3d world_from_shoulder[2];
  Eigen::Vector3d hand0[2];
  const Eigen::Vector3d forward = spec.world_from_torso.linear() * Eigen::Vector3d::UnitX();
  const Eigen::Isometry3d bases[2] = {spec.base_left, spec.base_right};
  std::vector<CocarryingSide> sides;
  Eigen::Isometry3d ee0_world[2];
  for (int i = 0; i < 2; ++i) {
    world_from_shoulder[i] = spec.world_from_torso * Eigen::Translation3d(p0[i]);
    hand0[i] = world_from_shoulder[i] * arms[i]->fk(q0[i]);
    Result<PandaModel> model = make_robot_model(spec.robot_model);
    if (!model) return with_context(spec.name, model);
    Eigen::Isometry3d ee = model->ee_pose(spec.robot_seed);
    ee.translation() = bases[i].inverse(Eigen::Isometry) * (hand0[i] + spec.object_depth * forward);
    Result<Vector7> q = panda_ik(*model, ee, spec.robot_seed);
    if (!q)
      return make_error(spec.name + ": the " + (i == 0 ? "left" : "right") +
                        " robot arm cannot reach its grasp: " + q.error());
    ee0_world[i] = bases[i] * model->ee_pose(*q);
    HumanArmOptions ho = spec.human;
    ho.world_from_shoulder = world_from_shoulder[i];
    Result<HumanArm> human = HumanArm::create(*arms[i], ho);
    if (!human) return with_context(spec.name, human);
    sides.push_back(CocarryingSide{std::move(*model), bases[i], std::move(*human), *q, q0[i]});
  }
  CocarryingSide right_side = std::move(sides[1]);
  sides.pop_back();
  CocarryingPlantOptions po = spec.plant;
  po.plant.intent.onset = spec.start_delay;  // the human adapts from the onset of guidance on
  Result<CocarryingPlant> plant =
      CocarryingPlant::create(std::move(sides[0]), std::move(right_side), po);
  if (!plant) return with_context(spec.name, plant);
  Result<robot::ObjectFrameReference> object =
      robot::ObjectFrameReference::create(hand0[0], hand0[1], ee0_world[0], ee0_world[1]);
  if (!object) return with_context(spec.name, object);
  std::vector<robot::CartesianImpedanceController> ctrl;
  for (int i = 0; i < 2; ++i) {
    Result<robot::CartesianImpedanceController> c =
        robot::CartesianImpedanceController::create(spec.impedance);
    if (!c) return with_context(spec.name, c);
    c->start(plant->panda_state(i));
    ctrl.push_back(std::move(*c));
  }

  // Each arm's muscles and their activation (docs/muscles.md).
  std::vector<HumanMuscles> muscles;
  for (int i = 0; i < 2; ++i) {
    Result<HumanMuscles> m = HumanMuscles::create(*arms[i], false);
    if (!m) return with_context(spec.name, m);
    muscles.push_back(std::move(*m));
  }

  // 3. The loop: human references, object frame, two impedance laws, the plant.
  const double dt = spec.plant.plant.control_period;
  const double t_end = spec.start_delay + plan_duration + spec.hold_time;
  const auto ticks = static_cast<std::size_t>(std::ceil(t_end / dt));
  std::size_t cursor[2] = {0, 0};
  Vector7 tau_prev[2] = {Vector7::Zero(), Vector7::Zero()};
  double score_time[2] = {0.0, 0.0};
  Vector4 sq_err[2] = {Vector4::Zero(), Vector4::Zero()};
  const fields::RulaOptions& rula_inputs = spec.design.rula;
  const auto score_of = [&](int i, const Vector4& q) {
    const auto v = fields::rula_surrogate(*arms[i], q, rula_inputs);
    return v ? v->value : NAN;
  };
  // Each arm's course from its start posture's score to that of the ergonomic posture at its
  // hand target (the TSEF's q*, what the CSEF planner aims for): one reference for both
  // methods, whose plans end at the same hands in different postures.
  std::vector<ScoreCourse> course;
  for (int i = 0; i < 2; ++i) {
    const fields::TsefSample star = (i == 0 ? left_ik : right_ik).solve(targets[i]);
    course.emplace_back(score_of(i, q0[i]), star.status == fields::TsefStatus::Ok
                                                ? score_of(i, star.q_star.head<4>())
                                                : NAN);
  }
  for (auto& a : r.arm) a.summary.ok = true;
  bool finite = true;
  for (std::size_t k = 0; k < ticks && finite; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double t_plan = t - spec.start_delay;
    Vector4 q_plan[2];
    Eigen::Vector3d hand_ref[2];
    for (int i = 0; i < 2; ++i) {
      const TrialResult& tr = r.arm[static_cast<std::size_t>(i)];
      q_plan[i] = detail::plan_at(tr.plan, tr.plan_time, t_plan, cursor[i]);
      hand_ref[i] = world_from_shoulder[i] * arms[i]->fk(q_plan[i]);
    }
    const robot::ObjectFrameReference::Pair pair = object->reference(hand_ref[0], hand_ref[1]);
    robot::ControlOutput out[2];
    for (int i = 0; i < 2; ++i) {
      const robot::CartesianPose& world_ref = i == 0 ? pair.left : pair.right;
      const robot::CartesianPose ref = robot::CartesianPose::from_transform(
          bases[i].inverse(Eigen::Isometry) * world_ref.to_transform());
      ctrl[static_cast<std::size_t>(i)].set_target(ref);
      const robot::PandaState state = plant->panda_state(i);
      out[i] = ctrl[static_cast<std::size_t>(i)].update(state);

      TrialResult& tr = r.arm[static_cast<std::size_t>(i)];
      TrialSummary& s = tr.summary;
      TrialLog& log = tr.log;
      const PlantState& ps = plant->state(i);
      const Vector4 qh = ps.q_human;
      auto sur = fields::rula_surrogate(*arms[i], qh, rula_inputs);
      auto rula = fields::rula_score(*arms[i], qh, rula_inputs);
      const double f_e = fields_[i]->sample(qh).value;
      log.time.push_back(t);
      log.q.push_back(ps.q);
      log.dq.push_back(ps.dq);
      log.tau.push_back(out[i].tau);
      log.reference.push_back(world_ref.position);
      log.ee.push_back(plant->ee_world(i).translation());
      log.hand.push_back(plant->hand_world(i));
      log.q_human.push_back(qh);
      log.q_planned.push_back(q_plan[i]);
      log.surrogate.push_back(sur ? sur->value : NAN);
      log.rula.push_back(rula ? rula->score_c : NAN);
      log.f_e.push_back(f_e);
      log.force.push_back(plant->grasp_force(i));
      // The measures over the scored window: the onset through the motion and the hold.
      if (t_plan >= 0.0) {
        score_time[i] += dt;
        course[static_cast<std::size_t>(i)].add(t_plan, dt, log.surrogate.back());
        s.mean_surrogate += dt * log.surrogate.back();
        s.mean_rula += dt * log.rula.back();
        s.mean_f_e += dt * f_e;
        s.f_e_positive += f_e > 0.0 ? dt : 0.0;
        sq_err[i] += dt * (qh - q_plan[i]).cwiseAbs2();
      }
      s.peak_force = std::max(s.peak_force, log.force.back().norm());
      s.max_torque = std::max(s.max_torque, out[i].tau.cwiseAbs().maxCoeff());
      if (k > 0)
        s.max_torque_rate =
            std::max(s.max_torque_rate, (out[i].tau - tau_prev[i]).cwiseAbs().maxCoeff() / dt);
      tau_prev[i] = out[i].tau;
    }
    const double dist = (plant->hand_world(1) - plant->hand_world(0)).norm();
    r.hand_distance.push_back(dist);
    r.object_force.push_back(plant->object_force());
    r.max_executed_coupling_error =
        std::max(r.max_executed_coupling_error, std::abs(dist - r.d_task));
    r.peak_object_force = std::max(r.peak_object_force, plant->object_force().norm());

    TickReport rep[2];
    for (int i = 0; i < 2; ++i) plant->set_planned_posture(i, q_plan[i]);
    plant->tick(out[0].tau, out[1].tau, rep[0], rep[1]);
    const bool in_window = t_plan >= 0.0;
    for (int i = 0; i < 2; ++i) {
      TrialResult& tr = r.arm[static_cast<std::size_t>(i)];
      tr.summary.effort += rep[i].effort;
      // The muscles of the tick: its last substep's torque at the posture it ends in.
      tr.log.activation.push_back(muscles[static_cast<std::size_t>(i)]
                                      .tick(plant->state(i).q_human, rep[i].tau_human, dt,
                                            in_window)
                                      .activation);
    }
    finite = rep[0].finite;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  for (int i = 0; i < 2; ++i) {
    TrialSummary& s = r.arm[static_cast<std::size_t>(i)].summary;
    s.ok = finite;
    s.activation = muscles[static_cast<std::size_t>(i)].summary();
    s.score_area = course[static_cast<std::size_t>(i)].area();
    s.half_time = course[static_cast<std::size_t>(i)].half_time();
    if (score_time[i] > 0.0) {
      s.mean_surrogate /= score_time[i];
      s.mean_rula /= score_time[i];
      s.mean_f_e /= score_time[i];
      s.f_e_positive /= score_time[i];
      s.rmse = (sq_err[i] / score_time[i]).cwiseSqrt();
    }
    s.final_hand_error = (plant->hand_world(i) - spec.world_from_torso * targets[i]).norm();
    s.sim_time = plant->time();
    s.wall_time = 0.5 * wall;  // the two arms share the run
  }
  return r;
}

}  // namespace csef::sim
