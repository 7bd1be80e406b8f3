#include "csef/fields/tsef_gradient.hpp"

#include <Eigen/Cholesky>

namespace csef::fields {

TaskVector tsef_gradient(const TaskJacobian& jacobian, const JointVector& grad_q, double lambda,
                         int frozen_joint) noexcept {
  TaskJacobian j = jacobian;
  JointVector g = grad_q;
  if (frozen_joint >= 0 && frozen_joint < j.cols()) {
    j.col(frozen_joint).setZero();  // same as dropping it: no motion through that joint
    g[frozen_joint] = 0.0;
  }
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxTaskDim,
                               kMaxTaskDim>;
  Square a = j * j.transpose();
  a.diagonal().array() += lambda * lambda;
  // (J#_lambda)^T grad f_e = (J J^T + lambda^2 I)^-1 J grad f_e; a is symmetric and, for
  // lambda > 0, positive definite.
  const TaskVector rhs = j * g;
  TaskVector out = a.ldlt().solve(rhs);
  if (!out.allFinite()) out.setZero();
  return out;
}

}  // namespace csef::fields
