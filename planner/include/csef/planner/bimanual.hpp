// Bimanual planning (paper section IV-B): two arms, each with its own baked CSEF (the
// `_left` / `_right` bakes) and exact TSEF solver, targets p_l and p_r, and the coupling
//   | |p_r - p_l| - d_task | < eps
// held at EVERY waypoint (the shared object's grasp distance). Target postures: with both
// targets fixed the problem separates into one TSEF problem per arm, solved globally by
// fields::TsefSolver (docs/planner.md says why not a joint SLSQP). Each step: the two arms'
// unconstrained Case 2 potential-field steps du, then the QP
//   min |d - du|^2  s.t.  c(q) + grad c(q) . d = 0,  lo <= q + d <= hi
// (an exact KKT solve when no bound is active, NLopt SLSQP otherwise), then Newton
// projections onto c = 0 so the nonlinear coupling error stays below eps / 10.
//
//   fields::TsefSolver left(left_def), right(right_def);    // definitions' sides checked
//   planner::BimanualPlan bp = planner::plan_bimanual(left_grid, left, right_grid, right,
//                                                     q0_l, q0_r, p_l, p_r, {});
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "csef/fields/tsef.hpp"
#include "csef/planner/case2.hpp"
#include "csef/planner/plan.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::planner {

struct BimanualOptions {
  /// Grasp distance d_task (m); NaN (the default): the hands' distance at the start.
  double d_task = std::numeric_limits<double>::quiet_NaN();
  double eps = 1e-3;           ///< coupling tolerance (m), > 0: a 1 mm grip slack
  PotentialOptions potential;  ///< per-arm potential field (as Case 2)
  double tol_m = 1e-4;         ///< |hand - target| goal tolerance per arm (m)
  double tol_rad = 1e-3;       ///< |q - q_d| goal tolerance per arm (rad)
  int max_iterations = 20000;  ///< step cap, >= 1
  TimingOptions timing;        ///< one time base for both arms, from their 8-joint arc length
};

struct BimanualPlan {
  Plan left;   ///< planner "csef_bimanual_left": waypoints, hands in the task frame
  Plan right;  ///< planner "csef_bimanual_right", same length and time stamps as left
  std::vector<double> coupling_error;  ///< | |p_r - p_l| - d_task | per waypoint (m)
  double d_task = 0.0;                 ///< the grasp distance used (m)
  PlanStatus status = PlanStatus::InvalidInput;
  std::string message;  ///< one line when status != Reached
  int iterations = 0;
  double wall_time_s = 0.0;
};

/// Plans both arms from (q0_l, q0_r) (rad) to the hand targets (p_l, p_r) (m, task frame).
/// Errors (InvalidInput, one line): an arm solver whose side is wrong (left/right swapped),
/// bad postures/targets/options, a start violating the coupling; Infeasible: targets whose
/// distance differs from d_task by eps or more, or a step the QP cannot make feasible.
BimanualPlan plan_bimanual(const runtime::Grid<4>& left_field, const fields::TsefSolver& left_ik,
                           const runtime::Grid<4>& right_field, const fields::TsefSolver& right_ik,
                           const fields::JointVector& q0_l, const fields::JointVector& q0_r,
                           const fields::TaskVector& p_l, const fields::TaskVector& p_r,
                           const BimanualOptions& options = {});

}  // namespace csef::planner
