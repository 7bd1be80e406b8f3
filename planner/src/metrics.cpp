#include "csef/planner/metrics.hpp"

#include <cmath>

#include "csef/planner/arm.hpp"

namespace csef::planner {
namespace {

bool finite_plan(const Plan& plan, int dof) {
  for (const auto& q : plan.q) {
    if (q.size() != dof || !q.allFinite()) return false;
  }
  return true;
}

}  // namespace

template <fields::KinematicModel M>
PathMetrics evaluate_path(const Plan& plan, const fields::CsefDefinition& analytic,
                          const M& model, const fields::TaskVector& p0_in,
                          const fields::TaskVector& target, const MetricTolerances& tol) {
  using Joints = typename M::Joints;
  using Task = typename M::Task;
  PathMetrics m;
  if (plan.q.empty() || !finite_plan(plan, M::kDof) || analytic.dim() != M::kDof) return m;
  Task p0 = Task::Zero();
  if (p0_in.size() == M::kTaskDim) p0 = p0_in;
  const bool has_target = target.size() == M::kTaskDim && target.allFinite();

  const Joints lo = lower_limits(model);
  const Joints hi = upper_limits(model);
  m.waypoints = static_cast<int>(plan.q.size());
  m.within_limits = true;
  double sum = 0.0;
  Task prev_hand = Task::Zero();
  for (std::size_t k = 0; k < plan.q.size(); ++k) {
    const Joints q = plan.q[k];
    const double f = fields::evaluate(analytic, plan.q[k]).value;
    sum += f;
    m.max_f_e = k == 0 ? f : std::max(m.max_f_e, f);
    const Task hand = p0 + model.fk(q);
    if (((q - lo).array() < -tol.joint_limit).any() || ((q - hi).array() > tol.joint_limit).any()) {
      m.within_limits = false;
    }
    if (k > 0) {
      const Joints prev_q = plan.q[k - 1];
      m.cartesian_length += (hand - prev_hand).norm();
      m.joint_length += (q - prev_q).norm();
      const double step = (q - prev_q).cwiseAbs().maxCoeff();
      m.max_joint_step = std::max(m.max_joint_step, step);
      const bool flagged = std::find(plan.branch_jumps.begin(), plan.branch_jumps.end(),
                                     static_cast<int>(k)) != plan.branch_jumps.end();
      if (flagged || step > tol.jump_rad) ++m.branch_jumps;
    }
    prev_hand = hand;
  }
  m.avg_f_e = sum / static_cast<double>(plan.q.size());
  if (has_target) {
    m.final_error_m = (prev_hand - Task(target)).norm();
    m.reached = m.final_error_m <= tol.target_m;
  } else {
    m.reached = plan.reached();
  }
  m.success = m.reached && m.within_limits && m.branch_jumps == 0 && plan.reached();
  return m;
}

PathMetrics evaluate_path(const Plan& plan, const fields::CsefDefinition& analytic,
                          const fields::ArmModel& model, const fields::TaskVector& p0,
                          const fields::TaskVector& target, const MetricTolerances& tol) {
  return fields::with_model(model, [&](const auto& m) {
    return evaluate_path(plan, analytic, m, p0, target, tol);
  });
}

// The library's instantiations: one per registered model.
#define CSEF_PLANNER_INSTANTIATE_METRICS(M)                                                  \
  template PathMetrics evaluate_path<M>(const Plan&, const fields::CsefDefinition&, const M&, \
                                        const fields::TaskVector&, const fields::TaskVector&, \
                                        const MetricTolerances&);
CSEF_FIELDS_REGISTERED_MODELS(CSEF_PLANNER_INSTANTIATE_METRICS)
#undef CSEF_PLANNER_INSTANTIATE_METRICS

}  // namespace csef::planner
