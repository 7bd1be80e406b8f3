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

}  // namespace

template <fields::KinematicModel M>
Plan plan_ptp(const runtime::Grid<M::kDof>& field, const M& arm, const typename M::Task& p0,
              const typename M::Joints& q0, const typename M::Task& target, const PtpOptions& o) {
  if constexpr (ClosestIk<M>::kSwivelSampled) {
    // Checked before anything else, as a plan with the default status and no waypoints.
    if (!(o.swivel_samples >= 16 && o.swivel_samples <= 1024)) {
      Plan plan;
      plan.planner = "ptp_minjerk";
      plan.message = "ptp options: swivel_samples must be in 16..1024";
      return plan;
    }
  }
  const ClosestIk<M> ik(arm, o.swivel_samples);
  detail::PlanBuilder<M> b("ptp_minjerk", arm, p0);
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
  const typename M::Joints lo = lower_limits(arm), hi = upper_limits(arm);
  if ((q0.array() < lo.array() - 1e-9).any() || (q0.array() > hi.array() + 1e-9).any())
    return fail(PlanStatus::InvalidInput,
                "start posture " + vec(q0) + " is outside the joint limits");
  const typename M::Task x0 = p0 + arm.fk(q0);
  if (!ik(target - p0, q0).found)
    return fail(PlanStatus::Unreachable, "target " + vec(target) + " is out of reach");

  // The path is timed by the hand's own minimum-jerk clock, so no set_timing: the builder
  // keeps the stamps given to add().
  const double distance = (target - x0).norm();
  const double T = std::max(o.min_duration, 15.0 / 8.0 * distance / o.max_hand_speed);
  const auto n = static_cast<std::size_t>(o.waypoints);
  b.reserve(n);
  b.add(q0, field.sample(q0).value, 0.0);
  typename M::Joints q = q0;
  int branch = ik.branch_of(q0);
  std::vector<int>& jumps = b.plan().branch_jumps;
  const fields::TaskVector a = to_task_vector(x0), bv = to_task_vector(target);
  for (std::size_t k = 1; k < n; ++k) {
    const double t = T * static_cast<double>(k) / static_cast<double>(n - 1);
    const typename M::Task x =
        min_jerk_state(a, bv, T, t).position.template head<M::kTaskDim>();
    const IkChoice<M::kDof> c = ik(x - p0, q);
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

// The library's instantiations: one per registered model.
#define CSEF_PLANNER_INSTANTIATE_PTP(M)                                                   \
  template Plan plan_ptp<M>(const runtime::Grid<M::kDof>&, const M&, const M::Task&,         \
                            const M::Joints&, const M::Task&, const PtpOptions&);
CSEF_FIELDS_REGISTERED_MODELS(CSEF_PLANNER_INSTANTIATE_PTP)
#undef CSEF_PLANNER_INSTANTIATE_PTP

}  // namespace csef::planner
