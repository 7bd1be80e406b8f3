// Case 2 (paper section IV-A, a target point p): first the target posture
//   q_d = argmin f_e(q) s.t. p0 + FK(q) = p, q in Omega_0
// (the TSEF problem at p: from a baked TSEF's q* layer when given, refined locally on the
// self-motion set of p; otherwise the exact per-point solver fields::TsefSolver), then the
// paper's potential field on the baked CSEF (section V-A):
//   d = w_goal (q_d - q)/|q_d - q| - w_grad s(q) grad f_e/|grad f_e| + w_noise xi,
//   q <- clamp_Omega0(q + min(a, |q_d - q|) d/|d|),
// with s(q) = min(1, |q_d - q| / goal_radius) fading the ergonomic push out at the goal
// and xi a seeded random unit vector; until |p0 + FK(q) - p| <= tol_m and |q - q_d| <=
// tol_rad. With w_goal > w_grad + w_noise every step makes progress towards q_d (see
// docs/planner.md), so the loop cannot cycle.
//
//   fields::TsefSolver ik(fields::paper_planar2_tsef());   // build once
//   planner::Plan plan = planner::plan_case2(grid, ik, q0, p, {});
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/fields/tsef.hpp"
#include "csef/fields/tsef_gradient.hpp"
#include "csef/planner/plan.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::planner {

/// Potential-field weights and step, shared by plan_case2 and OnlinePlanner.
struct PotentialOptions {
  double w_goal = 1.0;       ///< weight of the unit direction to q_d
  double w_grad = 0.5;       ///< weight of the unit negative CSEF gradient
  double w_noise = 0.05;     ///< weight of the seeded random unit perturbation
  double goal_radius = 0.2;  ///< rad: the gradient term fades out linearly inside it
  double step = 0.01;        ///< a: step length (rad), > 0
  std::uint64_t seed = 1;    ///< perturbation seed (same seed, same path)
};

/// The Case 2 planner's potential field: PotentialOptions with a 0.02 rad step (the online
/// planner keeps 0.01 rad per control tick). docs/planner.md, "Case 2", says why.
inline PotentialOptions case2_potential() noexcept {
  PotentialOptions p;
  p.step = 0.02;
  return p;
}

struct Case2Options {
  PotentialOptions potential = case2_potential();
  double tol_m = 1e-4;         ///< |p0 + FK(q) - p| goal tolerance (m)
  double tol_rad = 1e-3;       ///< |q - q_d| goal tolerance (rad)
  int max_iterations = 20000;  ///< step cap, >= 1
  TimingOptions timing;        ///< time stamps of the returned path (plan.hpp)
};

/// A baked TSEF's q* layer (the ergonomic IK projection), one grid per joint over the task
/// axes (m, task frame), values in rad. Built by the caller from the file (formats/), so
/// that this header needs no HDF5. `reachable` (same axes) is 1 where F_e < penalty.
template <int T>
struct BakedQStar {
  std::vector<runtime::Grid<T>> joints;  ///< dof grids: q*_i(p) (rad)
  runtime::Grid<T> value;                ///< F_e(p) (weighted rad), the penalty if unreachable
  double penalty = fields::kDefaultTsefPenalty;
};

/// Builds a BakedQStar from a baked TSEF's arrays: `value` (F_e per node, weighted rad) and
/// `q_star` (dof per node, node-major, rad) on `axes` (m). Errors name the layer at fault.
/// N is a task dimension, 1..fields::kMaxTaskDim (compiled into the library for each).
template <std::size_t N>
Result<BakedQStar<static_cast<int>(N)>> make_baked_q_star(
    const std::array<runtime::Axis, N>& axes, std::vector<float> value,
    const std::vector<float>& q_star, int dof, double penalty = fields::kDefaultTsefPenalty);

namespace detail {

/// The planners below for the model M that ik.definition() holds (`arm`, that very model).
/// Written once for every KinematicModel; compiled into the library for each registered
/// model (CSEF_FIELDS_REGISTERED_MODELS). The entries below reach them through one
/// fields::with_model on the solver's model.
template <fields::KinematicModel M>
Result<fields::JointVector> target_posture_for(const M& arm, const fields::TsefSolver& ik,
                                               const fields::TaskVector& p,
                                               const BakedQStar<M::kTaskDim>* baked);
template <fields::KinematicModel M>
Plan plan_case2_for(const M& arm, const runtime::Grid<M::kDof>& field,
                    const fields::TsefSolver& ik, const fields::JointVector& q0,
                    const fields::TaskVector& p, const Case2Options& options,
                    const BakedQStar<M::kTaskDim>* baked);

/// "the TSEF solver's model (upper_limb4) has 4 joints, the planner expects 2": the one-line
/// error of a field with `field_dof` axes (or, field_dof = 0, a bake with `bake_dim` axes)
/// that does not fit the solver's model.
std::string model_mismatch(const fields::TsefSolver& ik, int field_dof, int bake_dim);
/// The InvalidInput plan (planner csef_case2, no waypoints) carrying model_mismatch.
Plan case2_mismatch(const fields::TsefSolver& ik, int field_dof, int bake_dim);

}  // namespace detail

/// q_d for target p (m, task frame). With `baked`: the nearest node's q* (its IK branch),
/// then a local solve on FK^-1(p) from it (closed form per branch for the planar arm,
/// NLopt SLSQP otherwise); without (or null): ik.solve(p). InvalidInput / Unreachable on
/// failure, and an error when the bake's T task axes are not those of ik's model.
Result<fields::JointVector> target_posture(const fields::TsefSolver& ik,
                                           const fields::TaskVector& p);
template <int T>
Result<fields::JointVector> target_posture(const fields::TsefSolver& ik,
                                           const fields::TaskVector& p,
                                           const BakedQStar<T>* baked) {
  using Out = Result<fields::JointVector>;
  return fields::with_model(ik.definition().model, [&]<class M>([[maybe_unused]] const M& arm) {
    if constexpr (M::kTaskDim == T) {
      return Out(detail::target_posture_for(arm, ik, p, baked));
    } else {
      return Out(make_error(detail::model_mismatch(ik, 0, T)));
    }
  });
}

/// Case 2 from q0 (rad) to target p (m, task frame) on the baked CSEF `field` (D axes = the
/// model's joints, rad), for any registered model: the model, p0 and Omega_0 come from
/// ik.definition(); a field (or bake) whose dimension is not the model's gives an
/// InvalidInput plan. Never throws.
template <int D>
Plan plan_case2(const runtime::Grid<D>& field, const fields::TsefSolver& ik,
                const fields::JointVector& q0, const fields::TaskVector& p,
                const Case2Options& options = {}) {
  return fields::with_model(ik.definition().model, [&]<class M>([[maybe_unused]] const M& arm) {
    if constexpr (M::kDof == D) {
      return detail::plan_case2_for(arm, field, ik, q0, p, options,
                                    static_cast<const BakedQStar<M::kTaskDim>*>(nullptr));
    } else {
      return detail::case2_mismatch(ik, D, 0);
    }
  });
}
/// As above, with a baked TSEF's q* (T task axes) to seed the target posture (null: none).
template <int D, int T>
Plan plan_case2(const runtime::Grid<D>& field, const fields::TsefSolver& ik,
                const fields::JointVector& q0, const fields::TaskVector& p,
                const Case2Options& options, const BakedQStar<T>* baked) {
  return fields::with_model(ik.definition().model, [&]<class M>([[maybe_unused]] const M& arm) {
    if constexpr (M::kDof != D) {
      return detail::case2_mismatch(ik, D, 0);
    } else if constexpr (M::kTaskDim != T) {
      return detail::case2_mismatch(ik, 0, T);
    } else {
      return detail::plan_case2_for(arm, field, ik, q0, p, options, baked);
    }
  });
}

/// The potential-field walk from q0 to a known q_d (rad) alone (Case 2 without the IK), for
/// any registered model M (deduced from `arm`; compiled into the library for each).
/// p0 (m, task frame): task_dim entries or empty for zero. Never throws.
template <fields::KinematicModel M>
Plan plan_to_posture(const runtime::Grid<M::kDof>& field, const M& arm,
                     const fields::TaskVector& p0, const fields::JointVector& q0,
                     const fields::JointVector& q_d, const Case2Options& options = {});

}  // namespace csef::planner
