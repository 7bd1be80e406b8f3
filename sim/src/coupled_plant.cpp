#include "csef/sim/coupled_plant.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "csef/robot/panda.hpp"

namespace csef::sim {

CoupledPlant::CoupledPlant(PandaModel robot, std::optional<HumanArm> human,
                           const PlantOptions& options)
    : robot_(std::move(robot)), human_(std::move(human)), options_(options) {}

Result<CoupledPlant> CoupledPlant::create(PandaModel robot, std::optional<HumanArm> human,
                                          const PlantOptions& options, const Vector7& q0,
                                          const Vector4& q_human0) {
  if (!(options.control_period > 0.0) || !std::isfinite(options.control_period))
    return make_error("plant: control_period must be > 0 s");
  if (options.substeps < 1) return make_error("plant: substeps must be >= 1");
  if (!(options.grasp.stiffness >= 0.0) || !(options.grasp.damping >= 0.0) ||
      !std::isfinite(options.grasp.stiffness + options.grasp.damping))
    return make_error("plant: grasp stiffness and damping must be finite and >= 0");
  if (!(options.intent_time_constant >= 0.0))
    return make_error("plant: intent_time_constant must be >= 0 s");
  if (!q0.allFinite() || !q_human0.allFinite())
    return make_error("plant: start postures must be finite");
  CoupledPlant p(std::move(robot), std::move(human), options);
  p.state_.q = q0;
  p.state_.q_human = q_human0;
  p.state_.q_intent = q_human0;
  if (p.human_) {
    const Eigen::Isometry3d ee = p.robot_.ee_pose(q0);
    p.handle_ = ee.inverse(Eigen::Isometry) * p.human_->hand_position(q_human0);
  }
  return p;
}

Eigen::Vector3d CoupledPlant::handle_position() const noexcept {
  return robot_.ee_pose(state_.q) * handle_;
}

Eigen::Vector3d CoupledPlant::force_at(const Eigen::Isometry3d& ee,
                                       const Jacobian6x7& j) const noexcept {
  if (!human_) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d r = ee.linear() * handle_;
  const Eigen::Vector3d p_handle = ee.translation() + r;
  const Eigen::Vector3d v_handle =
      j.topRows<3>() * state_.dq + (j.bottomRows<3>() * state_.dq).cross(r);
  const Eigen::Vector3d p_hand = human_->hand_position(state_.q_human);
  const Eigen::Vector3d v_hand = human_->hand_jacobian(state_.q_human) * state_.dq_human;
  return options_.grasp.stiffness * (p_hand - p_handle) +
         options_.grasp.damping * (v_hand - v_handle);
}

Eigen::Vector3d CoupledPlant::grasp_force() const noexcept {
  return force_at(robot_.ee_pose(state_.q), robot_.zero_jacobian(state_.q));
}

double CoupledPlant::grasp_energy() const noexcept {
  if (!human_) return 0.0;
  const Eigen::Vector3d d = human_->hand_position(state_.q_human) - handle_position();
  return 0.5 * options_.grasp.stiffness * d.squaredNorm();
}

robot::PandaState CoupledPlant::panda_state() const noexcept {
  robot::PandaState s;
  s.q = state_.q;
  s.dq = state_.dq;
  s.O_T_EE = robot_.ee_pose(state_.q);
  s.zero_jacobian = robot_.zero_jacobian(state_.q);
  s.coriolis = robot_.coriolis(state_.q, state_.dq);
  s.mass = robot_.mass(state_.q);
  s.has_mass = true;
  if (human_) {
    const Eigen::Vector3d f = force_at(s.O_T_EE, s.zero_jacobian);
    s.external_wrench.head<3>() = f;
    s.external_wrench.tail<3>() = (s.O_T_EE.linear() * handle_).cross(f);
    s.has_external_wrench = true;
  }
  return s;
}

TickReport CoupledPlant::tick(const Vector7& tau_cmd) noexcept {
  TickReport rep;
  const double h = options_.control_period / options_.substeps;
  for (int k = 0; k < options_.substeps; ++k) {
    const Eigen::Isometry3d ee = robot_.ee_pose(state_.q);
    const Jacobian6x7 j = robot_.zero_jacobian(state_.q);
    const Eigen::Vector3d f = force_at(ee, j);
    Eigen::Matrix<double, 6, 1> wrench;
    wrench.head<3>() = f;
    wrench.tail<3>() = (ee.linear() * handle_).cross(f);
    Vector7 tau = tau_cmd + robot_.gravity(state_.q);
    if (options_.friction) tau -= panda_friction(state_.dq);
    rep.tau_applied = tau;
    const Vector7 ddq = robot_.acceleration(state_.q, state_.dq, tau + j.transpose() * wrench);
    if (human_) {
      const Vector4 tau_h = human_->muscle_torque(state_.q_human, state_.dq_human, state_.q_intent);
      const Vector4 ddqh = human_->acceleration(state_.q_human, state_.dq_human, tau_h, -f);
      state_.dq_human += h * ddqh;
      state_.q_human += h * state_.dq_human;
      if (options_.intent_time_constant > 0.0 && std::isfinite(options_.intent_time_constant))
        state_.q_intent += (h / options_.intent_time_constant) * (state_.q_human - state_.q_intent);
      rep.tau_human = tau_h;
      rep.effort += h * tau_h.squaredNorm();
    }
    state_.dq += h * ddq;
    state_.q += h * state_.dq;
    state_.time += h;
    rep.force = f;
  }
  rep.finite = state_.q.allFinite() && state_.dq.allFinite() && state_.q_human.allFinite() &&
               state_.dq_human.allFinite();
  return rep;
}

Result<Vector7> panda_ik(const PandaModel& model, const Eigen::Isometry3d& target,
                         const Vector7& seed) {
  if (!target.matrix().allFinite() || !seed.allFinite())
    return make_error("panda ik: target and seed must be finite");
  const Vector7 lo = robot::to_vector7(robot::kPandaQMin),
                hi = robot::to_vector7(robot::kPandaQMax);
  Vector7 q = seed.cwiseMax(lo).cwiseMin(hi);
  for (int it = 0; it < 500; ++it) {
    const Eigen::Isometry3d t = model.ee_pose(q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target.translation() - t.translation();
    const Eigen::AngleAxisd aa(target.linear() * t.linear().transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    if (e.norm() < 1e-9) return q;
    const Jacobian6x7 j = model.zero_jacobian(q);
    // Damped least squares from the seed (which keeps the redundancy near the seed).
    const Eigen::Matrix<double, 6, 6> a =
        j * j.transpose() + 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
    q = (q + j.transpose() * a.ldlt().solve(e)).cwiseMax(lo).cwiseMin(hi);
  }
  const Eigen::Isometry3d t = model.ee_pose(q);
  const Eigen::AngleAxisd aa(target.linear() * t.linear().transpose());
  if ((target.translation() - t.translation()).norm() < 1e-6 && std::abs(aa.angle()) < 1e-6)
    return q;
  return make_error("panda ik: no solution within the joint limits near the seed");
}

}  // namespace csef::sim
