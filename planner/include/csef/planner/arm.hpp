// Arm<Model>: what every planner needs to know about a kinematic model at compile time --
// its joint and task dimensions, forward kinematics and Jacobian on fixed-size Eigen types,
// and its joint limits Omega_0. Behaviour is chosen by the C++ type (one specialisation per
// model), never by comparing model names.
//
//   using A = planner::Arm<fields::PlanarArm2>;
//   A::Task p = A::fk(arm, q);          // m, shoulder frame
#pragma once

#include <Eigen/Core>

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/models/planar2/planar_arm2.hpp"
#include "csef/fields/tsef_gradient.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"

namespace csef::planner {

template <class Model>
struct Arm;

template <>
struct Arm<fields::PlanarArm2> {
  static constexpr int kDof = 2;
  static constexpr int kTaskDim = 2;
  using Joints = Eigen::Vector2d;    ///< rad
  using Task = Eigen::Vector2d;      ///< m
  using Jacobian = Eigen::Matrix2d;  ///< m/rad
  static Task fk(const fields::PlanarArm2& m, const Joints& q) noexcept { return m.fk(q); }
  static Jacobian jacobian(const fields::PlanarArm2& m, const Joints& q) noexcept {
    return m.jacobian(q);
  }
};

template <>
struct Arm<fields::UpperLimb4> {
  static constexpr int kDof = 4;
  static constexpr int kTaskDim = 3;
  using Joints = Eigen::Vector4d;                ///< rad
  using Task = Eigen::Vector3d;                  ///< m
  using Jacobian = Eigen::Matrix<double, 3, 4>;  ///< m/rad
  static Task fk(const fields::UpperLimb4& m, const Joints& q) noexcept { return m.fk(q); }
  static Jacobian jacobian(const fields::UpperLimb4& m, const Joints& q) noexcept {
    return m.jacobian(q);
  }
};

/// Joint limits Omega_0 (rad) of a model as fixed-size vectors.
template <class Model>
typename Arm<Model>::Joints lower_limits(const Model& m) noexcept {
  return m.info().lower.template head<Arm<Model>::kDof>();
}
template <class Model>
typename Arm<Model>::Joints upper_limits(const Model& m) noexcept {
  return m.info().upper.template head<Arm<Model>::kDof>();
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

}  // namespace csef::planner
