// Path metrics shared by every planner (paper Table I): average and maximum f_e along the
// path from the ANALYTIC CSEF (so the baked grid's interpolation error flatters no one),
// Cartesian and joint-space path lengths, success. And median_time() for the computation
// time column.
//
//   planner::PathMetrics m = planner::evaluate_path(plan, fields::paper_planar2_csef(), arm,
//                                                   p0, target, {});
//   double t = planner::median_time(25, [&] { (void)planner::plan_case2(...); });
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

#include "csef/fields/csef.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/planner/plan.hpp"

namespace csef::planner {

struct MetricTolerances {
  double target_m = 1e-3;     ///< |p0 + FK(q_last) - target| <= this counts as reached (m)
  double joint_limit = 1e-9;  ///< slack on Omega_0 (rad), for rounding at a clamped limit
  double jump_rad = 0.5;      ///< a single-step joint change above this (max norm, rad) is a
                              ///< branch jump even if the planner did not flag it
};

struct PathMetrics {
  int waypoints = 0;
  double avg_f_e = 0.0;           ///< mean of analytic f_e(q_k) over the waypoints (weighted rad)
  double max_f_e = 0.0;           ///< max of analytic f_e(q_k) (weighted rad)
  double cartesian_length = 0.0;  ///< sum |hand_k - hand_{k-1}| with hand = p0 + FK(q_k) (m)
  double joint_length = 0.0;      ///< sum |q_k - q_{k-1}| (Euclidean, rad)
  double final_error_m = 0.0;     ///< |p0 + FK(q_last) - target| (m); 0 without a target
  double max_joint_step = 0.0;    ///< max_k |q_k - q_{k-1}|_inf (rad)
  int branch_jumps = 0;           ///< flagged by the planner or steps above jump_rad
  bool within_limits = false;     ///< every q_k in Omega_0 (+ slack)
  bool reached = false;           ///< final_error_m <= target_m (no target: plan.reached())
  bool success = false;           ///< reached && within_limits && branch_jumps == 0 && the
                                  ///< planner reported Reached, and the path is not empty
};

/// Metrics of `plan` against the analytic field and `model` placed at p0 (m, task frame).
/// `target` (m, task frame) may be empty (size 0) for a plan with no target point (Case 1).
/// An empty or NaN-containing plan gives all-zero metrics with success = false. For any
/// registered model M (deduced from `model`; compiled into the library for each).
template <fields::KinematicModel M>
PathMetrics evaluate_path(const Plan& plan, const fields::CsefDefinition& analytic,
                          const M& model, const fields::TaskVector& p0,
                          const fields::TaskVector& target, const MetricTolerances& tol = {});
/// As above for the model an ArmModel holds (one dispatch).
PathMetrics evaluate_path(const Plan& plan, const fields::CsefDefinition& analytic,
                          const fields::ArmModel& model, const fields::TaskVector& p0,
                          const fields::TaskVector& target, const MetricTolerances& tol = {});

/// Median wall time (s) of `repeats` (>= 1) calls of f(), timed one by one with
/// std::chrono::steady_clock. For the computation-time column; never asserted in tests.
template <class F>
double median_time(int repeats, F&& f) {
  std::vector<double> t(static_cast<std::size_t>(std::max(repeats, 1)));
  for (double& ti : t) {
    const auto a = std::chrono::steady_clock::now();
    f();
    const auto b = std::chrono::steady_clock::now();
    ti = std::chrono::duration<double>(b - a).count();
  }
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.size() / 2), t.end());
  return t[t.size() / 2];
}

}  // namespace csef::planner
