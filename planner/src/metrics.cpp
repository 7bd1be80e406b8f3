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

template <class Model>
PathMetrics evaluate(const Plan& plan, const fields::CsefDefinition& analytic, const Model& model,
                     const fields::TaskVector& p0_in, const fields::TaskVector& target,
                     const MetricTolerances& tol) {
  using A = Arm<Model>;
  PathMetrics m;
  if (plan.q.empty() || !finite_plan(plan, A::kDof) || analytic.dim() != A::kDof) return m;
  typename A::Task p0 = A::Task::Zero();
  if (p0_in.size() == A::kTaskDim) p0 = p0_in;
  const bool has_target = target.size() == A::kTaskDim && target.allFinite();

  const typename A::Joints lo = lower_limits(model);
  const typename A::Joints hi = upper_limits(model);
  m.waypoints = static_cast<int>(plan.q.size());
  m.within_limits = true;
  double sum = 0.0;
  typename A::Task prev_hand = A::Task::Zero();
  for (std::size_t k = 0; k < plan.q.size(); ++k) {
    const typename A::Joints q = plan.q[k];
    const double f = fields::evaluate(analytic, plan.q[k]).value;
    sum += f;
    m.max_f_e = k == 0 ? f : std::max(m.max_f_e, f);
    const typename A::Task hand = p0 + A::fk(model, q);
    if (((q - lo).array() < -tol.joint_limit).any() || ((q - hi).array() > tol.joint_limit).any()) {
      m.within_limits = false;
    }
    if (k > 0) {
      const typename A::Joints prev_q = plan.q[k - 1];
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
    m.final_error_m = (prev_hand - typename A::Task(target)).norm();
    m.reached = m.final_error_m <= tol.target_m;
  } else {
    m.reached = plan.reached();
  }
  m.success = m.reached && m.within_limits && m.branch_jumps == 0 && plan.reached();
  return m;
}

}  // namespace

PathMetrics evaluate_path(const Plan& plan, const fields::CsefDefinition& analytic,
                          const fields::PlanarArm2& model, const fields::TaskVector& p0,
                          const fields::TaskVector& target, const MetricTolerances& tol) {
  return evaluate(plan, analytic, model, p0, target, tol);
}

PathMetrics evaluate_path(const Plan& plan, const fields::CsefDefinition& analytic,
                          const fields::UpperLimb4& model, const fields::TaskVector& p0,
                          const fields::TaskVector& target, const MetricTolerances& tol) {
  return evaluate(plan, analytic, model, p0, target, tol);
}

}  // namespace csef::planner
