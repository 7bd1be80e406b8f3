#include "csef/planner/ptp_planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "csef/planner/arm.hpp"
#include "csef/planner/closest_ik.hpp"
#include "csef/planner/min_jerk.hpp"
#include "plan_builder.hpp"

namespace csef::planner {

namespace {

std::string vec(const Eigen::VectorXd& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

template <class Model>
Plan ptp(const runtime::Grid<Arm<Model>::kDof>& field, const Model& arm, const ClosestIk<Model>& ik,
         const typename Arm<Model>::Task& p0, const typename Arm<Model>::Joints& q0,
         const typename Arm<Model>::Task& target, const PtpOptions& o) {
  using A = Arm<Model>;
  detail::PlanBuilder<Model> b("ptp_minjerk", arm, p0);
  auto fail = [&](PlanStatus s, std::string why) { return b.finish(s, 0, std::move(why)); };
  if (!q0.allFinite())
    return fail(PlanStatus::InvalidInput, "start posture has NaN/inf: " + vec(q0));
  if (!target.allFinite() || !p0.allFinite())
    return fail(PlanStatus::InvalidInput, "target or p0 has NaN/inf");
  if (!(o.waypoints >= 2 && o.waypoints <= 1000000) || !(o.max_hand_speed > 0.0) ||
      !std::isfinite(o.max_hand_speed) || !(o.min_duration >= 0.0) ||
      !std::isfinite(o.min_duration) || !(o.jump_rad > 0.0))
    return fail(PlanStatus::InvalidInput,
                "ptp options: need waypoints in 2..1000000, max_hand_speed > 0, "
                "min_duration >= 0, jump_rad > 0");
  if (field.empty()) return fail(PlanStatus::InvalidInput, "the CSEF grid is empty");
  const typename A::Joints lo = lower_limits(arm), hi = upper_limits(arm);
  if ((q0.array() < lo.array() - 1e-9).any() || (q0.array() > hi.array() + 1e-9).any())
    return fail(PlanStatus::InvalidInput,
                "start posture " + vec(q0) + " is outside the joint limits");
  const typename A::Task x0 = p0 + A::fk(arm, q0);
  if (!ik(target - p0, q0).found)
    return fail(PlanStatus::Unreachable, "target " + vec(target) + " is out of reach");

  // The path is timed by the hand's own minimum-jerk clock, so no set_timing: the builder
  // keeps the stamps given to add().
  const double distance = (target - x0).norm();
  const double T = std::max(o.min_duration, 15.0 / 8.0 * distance / o.max_hand_speed);
  const auto n = static_cast<std::size_t>(o.waypoints);
  b.reserve(n);
  b.add(q0, field.sample(q0).value, 0.0);
  typename A::Joints q = q0;
  int branch = ik.branch_of(q0);
  std::vector<int>& jumps = b.plan().branch_jumps;
  const fields::TaskVector a = to_task_vector(x0), bv = to_task_vector(target);
  for (std::size_t k = 1; k < n; ++k) {
    const double t = T * static_cast<double>(k) / static_cast<double>(n - 1);
    const typename A::Task x = min_jerk_state(a, bv, T, t).position.template head<A::kTaskDim>();
    const IkChoice<A::kDof> c = ik(x - p0, q);
    if (!c.found) {
      return b.finish(
          PlanStatus::Unreachable, static_cast<int>(k),
          "the line leaves the reach at t = " + std::to_string(t) + " s, hand " + vec(x));
    }
    if (c.branch != branch || (c.q - q).cwiseAbs().maxCoeff() > o.jump_rad)
      jumps.push_back(static_cast<int>(k));
    branch = c.branch;
    q = c.q;
    b.add(q, field.sample(q).value, t);
  }
  if (jumps.empty()) return b.finish(PlanStatus::Reached, o.waypoints);
  const std::string why = std::to_string(jumps.size()) +
                          " IK branch jump(s), the first at waypoint " +
                          std::to_string(jumps.front());
  return b.finish(PlanStatus::BranchJump, o.waypoints, why);
}

}  // namespace

Plan plan_ptp(const runtime::Grid<2>& field, const fields::PlanarArm2& arm,
              const Eigen::Vector2d& p0, const Eigen::Vector2d& q0, const Eigen::Vector2d& target,
              const PtpOptions& options) {
  return ptp(field, arm, ClosestIk<fields::PlanarArm2>(arm), p0, q0, target, options);
}

Plan plan_ptp(const runtime::Grid<4>& field, const fields::UpperLimb4& arm,
              const Eigen::Vector3d& p0, const Eigen::Vector4d& q0, const Eigen::Vector3d& target,
              const PtpOptions& options) {
  if (!(options.swivel_samples >= 16 && options.swivel_samples <= 1024)) {
    Plan plan;
    plan.planner = "ptp_minjerk";
    plan.message = "ptp options: swivel_samples must be in 16..1024";
    return plan;
  }
  return ptp(field, arm, ClosestIk<fields::UpperLimb4>(arm, options.swivel_samples), p0, q0, target,
             options);
}

}  // namespace csef::planner
