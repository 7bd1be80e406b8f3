// The TSEF task-space baseline (the paper's comparison, after Merikh Nejadasl et al., IJRR
// 43(12), 2024): A* over the baked TSEF's voxels (grid_astar.hpp) from the voxel of the
// human's hand to the voxel of the target; the posture at each waypoint is the voxel's
// stored q* (its IK branch), and the last waypoint is the target itself with the follower's
// IK from there (closest_ik.hpp). The plan's f_e is F_e of the voxels (the field this
// planner plans on); metrics.hpp evaluates the postures with the analytic CSEF.
//
// Its failures are reported, never hidden: no path (NoPath), the expansion cap
// (MaxIterations), and joint-space jumps where consecutive waypoints take different IK
// branches or move more than jump_rad (flagged in plan.branch_jumps, status BranchJump;
// the path is not smoothed).
#pragma once

#include <Eigen/Core>

#include "csef/fields/model_registry.hpp"
#include "csef/planner/grid_astar.hpp"
#include "csef/planner/plan.hpp"
#include "csef/planner/tsef_graph.hpp"

namespace csef::planner {

struct TsefPlannerOptions {
  AstarOptions search;       ///< lambda and the expansion cap
  double jump_rad = 0.5;     ///< rad, > 0: a single-step change above this (max norm) is a jump
  int swivel_samples = 128;  ///< upper limb: swivel sweep of the last waypoint's IK (16..1024)
};

/// Plans from posture q0 (rad) to `target` (m, task frame; p0 the shoulder origin in the
/// task frame, which the graph's axes share). The graph must pass validate() and match the
/// model's dof. Status: Reached, BranchJump, NoPath, MaxIterations, Unreachable (the target's
/// voxel or the target itself is out of reach), InvalidInput (NaN, q0 outside Omega_0, bad
/// options, an invalid or mismatched graph). plan.iterations = A* expansions. `search` is
/// reused between calls (one per thread).
/// For any registered model M (deduced from `arm`; compiled into the library for each, as
/// CSEF_FIELDS_REGISTERED_MODELS lists them), with M's follower IK (ClosestIk<M>) for the
/// last waypoint and M's branch ids for the jumps.
template <fields::KinematicModel M>
Plan plan_tsef(const TsefGraph& graph, AstarSearch& search, const M& arm,
               const typename M::Task& p0, const typename M::Joints& q0,
               const typename M::Task& target, const TsefPlannerOptions& options = {});

}  // namespace csef::planner
