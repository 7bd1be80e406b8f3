// The point-to-point baseline (paper section V-B): the hand moves along the straight
// task-space line from where it is to the target with the minimum-jerk timing of Flash and
// Hogan (min_jerk.hpp); the posture along it is the follower's own choice, the
// continuity-preserving IK (closest_ik.hpp). Nothing ergonomic steers it: its f_e is only
// evaluated, from the baked CSEF, so the comparison with the CSEF planner is like for like.
//
//   planner::Plan ptp = planner::plan_ptp(grid, arm, p0, q0, target, {});
#pragma once

#include <Eigen/Core>

#include "csef/fields/model_registry.hpp"
#include "csef/planner/plan.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::planner {

struct PtpOptions {
  int waypoints = 101;          ///< samples of the quintic at equal time steps, 2..1000000
  double max_hand_speed = 0.5;  ///< m/s, > 0: T = 15/8 |target - hand| / max_hand_speed ...
  double min_duration = 0.5;    ///< s, >= 0: ... but at least this long
  double jump_rad = 0.5;        ///< rad, > 0: a single-step joint change above this (max norm)
                                ///< is flagged as a branch jump, as is any change of IK branch
  int swivel_samples = 128;     ///< upper limb: swivel sweep of the IK (16..1024)
};

/// Plans the hand from p0 + FK(q0) to `target` (m, task frame; p0 the shoulder origin in the
/// task frame) and fills every Plan member, time included (t_k = T k / (waypoints - 1), the
/// quintic's own timing). f_e from `field` (the baked CSEF of the arm). Status:
///   Reached       the line was followed to the target without a branch jump;
///   BranchJump    followed, but the IK switched branch or jumped (plan.branch_jumps);
///   Unreachable   the target or a point of the line is outside the reach within Omega_0
///                 (the plan holds the waypoints up to there);
///   InvalidInput  NaN/inf input, q0 outside Omega_0, bad options or an empty field.
///
/// For any registered model M (deduced from `arm`; compiled into the library for each, as
/// CSEF_FIELDS_REGISTERED_MODELS lists them), with M's follower IK (ClosestIk<M>,
/// closest_ik.hpp); swivel_samples is checked only for a model whose IK samples a swivel.
template <fields::KinematicModel M>
Plan plan_ptp(const runtime::Grid<M::kDof>& field, const M& arm, const typename M::Task& p0,
              const typename M::Joints& q0, const typename M::Task& target,
              const PtpOptions& options = {});

}  // namespace csef::planner
