#include "csef/planner/tsef_planner.hpp"

#include <cmath>
#include <string>

#include "csef/planner/arm.hpp"
#include "csef/planner/closest_ik.hpp"
#include "plan_builder.hpp"

namespace csef::planner {

template <fields::KinematicModel M>
Plan plan_tsef(const TsefGraph& g, AstarSearch& search, const M& arm, const typename M::Task& p0,
               const typename M::Joints& q0, const typename M::Task& target,
               const TsefPlannerOptions& o) {
  using Joints = typename M::Joints;
  using Task = typename M::Task;
  detail::PlanBuilder<M> b("tsef_astar", arm, p0);
  int iterations = 0;
  auto finish = [&](PlanStatus s, std::string why) {
    return b.finish(s, iterations, std::move(why));
  };
  if (!q0.allFinite() || !target.allFinite() || !p0.allFinite())
    return finish(PlanStatus::InvalidInput, "start posture, target or p0 has NaN/inf");
  if (!(o.jump_rad > 0.0) || !(o.search.lambda >= 0.0) || !std::isfinite(o.search.lambda))
    return finish(PlanStatus::InvalidInput, "tsef options: need jump_rad > 0 and lambda >= 0");
  if (Result<void> valid = validate(g); !valid)
    return finish(PlanStatus::InvalidInput, valid.error());
  if (g.dof != M::kDof || g.dim() != M::kTaskDim)
    return finish(PlanStatus::InvalidInput, "TSEF graph has " + std::to_string(g.dim()) +
                                                " axes and " + std::to_string(g.dof) +
                                                " joints, the arm " + std::to_string(M::kTaskDim) +
                                                " and " + std::to_string(M::kDof));
  const Joints lo = lower_limits(arm), hi = upper_limits(arm);
  if ((q0.array() < lo.array() - 1e-9).any() || (q0.array() > hi.array() + 1e-9).any())
    return finish(PlanStatus::InvalidInput, "start posture is outside the joint limits");
  const ClosestIk<M> ik(arm, o.swivel_samples);
  const Task x0 = p0 + arm.fk(q0);
  const std::size_t s = g.nearest(to_task_vector(x0));
  const std::size_t e = g.nearest(to_task_vector(target));
  if (!ik(target - p0, q0).found || !g.reachable[e])
    return finish(PlanStatus::Unreachable, "the target is out of reach");
  if (!g.reachable[s])
    return finish(PlanStatus::NoPath, "the start hand position's voxel is marked unreachable");

  const AstarResult r = search.run(g, s, e, o.search);
  iterations = static_cast<int>(r.expansions);
  if (r.status == AstarStatus::MaxExpansions)
    return finish(PlanStatus::MaxIterations,
                  "A* hit the expansion cap of " + std::to_string(o.search.max_expansions));
  if (r.status == AstarStatus::NoPath)
    return finish(PlanStatus::NoPath, "no path over the reachable voxels");
  if (r.status != AstarStatus::Found) return finish(PlanStatus::InvalidInput, "A* input");

  // The found path is timed like the CSEF planners' paths (the default timing).
  b.set_timing(TimingOptions{});
  b.reserve(r.path.size() + 2);
  const Plan& plan = b.plan();
  std::vector<int>& jumps = b.plan().branch_jumps;
  auto push = [&](const Joints& q, double fe) {
    const int k = static_cast<int>(plan.q.size());
    if (k > 0) {
      const Joints prev = plan.q.back().template head<M::kDof>();
      if (ClosestIk<M>::branch_of(q) != ClosestIk<M>::branch_of(prev) ||
          (q - prev).cwiseAbs().maxCoeff() > o.jump_rad)
        jumps.push_back(k);
    }
    b.add(q, fe);
  };
  // The human starts where they are; the first voxel's q* may already be another branch.
  push(q0, g.value[s]);
  for (const std::size_t v : r.path) push(g.q(v).template head<M::kDof>(), g.value[v]);
  // The target itself, from the last voxel's posture.
  const IkChoice<M::kDof> last = ik(target - p0, plan.q.back().template head<M::kDof>());
  if (last.found) push(last.q, g.value[e]);
  if (!jumps.empty())
    return finish(PlanStatus::BranchJump,
                  std::to_string(jumps.size()) +
                      " joint-space jump(s) between voxel postures, the first at waypoint " +
                      std::to_string(jumps.front()));
  return finish(PlanStatus::Reached, "");
}

// The library's instantiations: one per registered model.
#define CSEF_PLANNER_INSTANTIATE_TSEF(M)                                                   \
  template Plan plan_tsef<M>(const TsefGraph&, AstarSearch&, const M&, const M::Task&,        \
                             const M::Joints&, const M::Task&, const TsefPlannerOptions&);
CSEF_FIELDS_REGISTERED_MODELS(CSEF_PLANNER_INSTANTIATE_TSEF)
#undef CSEF_PLANNER_INSTANTIATE_TSEF

}  // namespace csef::planner
