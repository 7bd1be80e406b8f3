// Case 1 (paper section IV-A, no target point): gradient flow on the baked CSEF (eq. (5)),
//   q <- clamp_Omega0(q - a W^-2 grad f_e(q) / |W^-1 grad f_e(q)|),
// i.e. a fixed step a (weighted rad) in the W metric: in u = W q the CSEF is a Euclidean
// distance whose gradient has unit norm, so every step moves the posture by exactly a
// in ||W dq||, and the path is the W-metric straight line to the closest point of Omega.
// Stops when f_e <= tol (Reached) or a step no longer lowers f_e (Stuck).
//
//   planner::Case1Options o;  o.weights = fields::paper_planar2_csef().weights;
//   planner::Plan plan = planner::plan_case1(grid, arm, p0, q0, o);
#pragma once

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/fields/tsef_gradient.hpp"
#include "csef/planner/plan.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::planner {

struct Case1Options {
  fields::JointVector weights;  ///< w of W = diag(w) (dimensionless, > 0); empty: all 1
  double step = 0.01;           ///< a: W-metric step (weighted rad), > 0
  double tolerance = 1e-3;      ///< stop when f_e <= this (weighted rad), >= 0
  int max_iterations = 20000;   ///< step cap, >= 1
  TimingOptions timing;         ///< time stamps of the returned path (plan.hpp)
};

/// Gradient flow from q0 (rad) on the baked CSEF `field` (axes = the model's joints, rad) for
/// any registered model M (deduced from `arm`). p0 (m, task frame, task_dim entries or empty
/// for zero) places the model for the hand path. Never throws; bad input -> InvalidInput with
/// a one-line message. Compiled into the library for every registered model
/// (CSEF_FIELDS_REGISTERED_MODELS); another M does not link.
template <fields::KinematicModel M>
Plan plan_case1(const runtime::Grid<M::kDof>& field, const M& arm, const fields::TaskVector& p0,
                const fields::JointVector& q0, const Case1Options& options = {});

}  // namespace csef::planner
