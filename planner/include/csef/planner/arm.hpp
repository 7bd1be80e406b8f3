// The planners' helpers on a kinematic model M (fields::KinematicModel): its joint limits
// Omega_0 as M's fixed-size joint vector, and the fixed-size to bounded-dynamic vector
// conversions of the Plan's waypoints. Everything else a planner needs -- M::Joints,
// M::Task, M::Jacobian, M::kDof, M::kTaskDim, m.fk(q), m.jacobian(q) -- is the concept's own.
//
//   const typename M::Joints lo = planner::lower_limits(arm);   // rad
//   plan.q.push_back(planner::to_joint_vector(q));
#pragma once

#include <Eigen/Core>

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/kinematic_model.hpp"
#include "csef/fields/task_vector.hpp"

namespace csef::planner {

/// Joint limits Omega_0 (rad) of a model as its fixed-size joint vector.
template <fields::KinematicModel M>
typename M::Joints lower_limits(const M& m) noexcept {
  return m.info().lower.template head<M::kDof>();
}
template <fields::KinematicModel M>
typename M::Joints upper_limits(const M& m) noexcept {
  return m.info().upper.template head<M::kDof>();
}

/// Fixed <-> bounded-dynamic conversions (no allocation).
template <int N>
fields::JointVector to_joint_vector(const Eigen::Matrix<double, N, 1>& v) noexcept {
  fields::JointVector j(N);
  j = v;
  return j;
}
template <int N>
fields::TaskVector to_task_vector(const Eigen::Matrix<double, N, 1>& v) noexcept {
  fields::TaskVector t(N);
  t = v;
  return t;
}

/// Deprecated: the model's own members under the old names (Arm<M>::kDof is M::kDof,
/// Arm<M>::fk(m, q) is m.fk(q)), kept only until the callers that still name it
/// (apps/cli/src/plan_session.cpp) use M directly; no planner uses it.
template <fields::KinematicModel M>
struct Arm {
  static constexpr int kDof = M::kDof;
  static constexpr int kTaskDim = M::kTaskDim;
  using Joints = typename M::Joints;      ///< rad
  using Task = typename M::Task;          ///< m
  using Jacobian = typename M::Jacobian;  ///< m/rad
  static Task fk(const M& m, const Joints& q) noexcept { return m.fk(q); }
  static Jacobian jacobian(const M& m, const Joints& q) noexcept { return m.jacobian(q); }
};

}  // namespace csef::planner
