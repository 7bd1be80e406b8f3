// Plan: the one result type every planner returns (the CSEF planners, the TSEF A* and the
// PTP baselines), and the time parametrisation that turns a geometric joint path into a
// timed reference.
//
//   planner::Plan plan = planner::plan_case2(grid, arm, q0, p, options);
//   if (plan.status != planner::PlanStatus::Reached) std::cerr << plan.message << '\n';
//   planner::time_parametrise(plan, {2.0, 0.0});   // re-times it at 2 rad/s
#pragma once

#include <string>
#include <vector>

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/tsef_gradient.hpp"

namespace csef::planner {

enum class PlanStatus {
  Reached = 0,        ///< the goal test passed (target within tolerance, or f_e <= tol)
  MaxIterations = 1,  ///< the iteration cap was hit before the goal test passed
  Stuck = 2,          ///< the step stalled (no progress) away from the goal
  Unreachable = 3,    ///< the target lies outside the arm's reach within Omega_0
  InvalidInput = 4,   ///< NaN/inf posture or target, wrong dimension, bad option, empty field
  NoPath = 5,         ///< a graph search exhausted its graph (TSEF baseline)
  BranchJump = 6,     ///< a path was found but consecutive waypoints switch IK branch
  Infeasible = 7,     ///< a constraint (e.g. the bimanual coupling) cannot be satisfied
};

/// Stable snake_case name ("reached", "max_iterations", ...) for CSV files and logs.
const char* to_string(PlanStatus status) noexcept;

/// A planned motion. All vectors have one entry per waypoint k = 0..size()-1 (the CSEF
/// planners time their paths by time_parametrise() with their options' timing). Never contains NaN:
/// a failed plan holds the waypoints reached so far (at least the start when it was valid), or
/// nothing.
struct Plan {
  std::string planner;  ///< e.g. "csef_case2", "tsef_astar", "ptp_minjerk"
  PlanStatus status = PlanStatus::InvalidInput;
  std::string message;                   ///< one line saying why, when status != Reached
  std::vector<fields::JointVector> q;    ///< joint path q_k (rad)
  std::vector<fields::TaskVector> hand;  ///< hand path p0 + FK(q_k) (m, task frame)
  std::vector<double> time;              ///< time stamps t_k (s), t_0 = 0, non-decreasing
  std::vector<double> f_e;               ///< f_e(q_k) from the field the planner used
                                         ///< (weighted rad; for the TSEF baseline F_e(p_k))
  std::vector<int> branch_jumps;         ///< waypoint indices k where k-1 -> k switches
                                         ///< IK branch (flagged by the planner, never hidden)
  fields::JointVector q_target;          ///< target posture q_d (rad) when the planner had one
  int iterations = 0;                    ///< planner iterations (steps, expansions)
  double wall_time_s = 0.0;              ///< wall-clock time spent planning (s)

  std::size_t size() const noexcept { return q.size(); }
  bool reached() const noexcept { return status == PlanStatus::Reached; }
};

/// Time parametrisation rule (docs/planner.md): the geometric path is traversed along its
/// joint-space arc length s (Euclidean, rad) with a minimum-jerk (quintic, rest-to-rest)
/// profile s(t) = L (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T. Its peak rate is
/// 15/8 L / T, so T = max(min_duration, 15/8 L / max_joint_speed) keeps |dq/dt| <=
/// max_joint_speed (and so every single joint's speed) along a piecewise-linear path.
struct TimingOptions {
  double max_joint_speed = 1.0;  ///< rad/s, > 0: a brisk but comfortable guided arm motion
  double min_duration = 0.0;     ///< s, >= 0: lower bound on T (0: from the speed alone)
};

/// Fills plan.time (s) by the rule above; t_0 = 0, t_last = T. A path of zero length gets
/// all-zero stamps (T = min_duration at the last waypoint if > 0). Returns false (and leaves
/// plan.time empty) for non-positive or non-finite options. Allocates plan.time only.
bool time_parametrise(Plan& plan, const TimingOptions& options);

/// The same rule from cumulative arc lengths s_k (rad, s_0 = 0, non-decreasing) instead of a
/// plan's postures (e.g. the 8 joints of two arms); empty on bad options or input.
std::vector<double> time_stamps(const std::vector<double>& arc_length,
                                const TimingOptions& options);

/// The minimum-jerk phase: 10 tau^3 - 15 tau^4 + 6 tau^5 for tau in [0, 1] (clamped).
double min_jerk_phase(double tau) noexcept;
/// Its inverse on [0, 1] (safeguarded Newton until the phase is within 1e-13 of s).
double min_jerk_phase_inverse(double s) noexcept;

}  // namespace csef::planner
