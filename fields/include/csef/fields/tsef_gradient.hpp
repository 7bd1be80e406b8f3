// The paper's TSEF gradient (eqs. (9)-(11)): grad F_e(p) = (grad f_e(q*))^T J#_lambda with
// the damped right pseudoinverse J#_lambda = J^T (J J^T + lambda^2 I)^-1.
//
// Why it is exact: at an interior minimiser of f_e on the self-motion set, grad f_e(q*) is
// orthogonal to the nullspace of J, i.e. grad f_e = J^T mu for the Lagrange multiplier mu,
// and grad F_e = mu = (J J^T)^-1 J grad f_e; lambda > 0 only biases this by ~(lambda/sigma)^2
// for singular values sigma of J. When the minimiser sits on a joint limit (an arc end) the
// limited joint stays put as p moves, so the same formula applies to J and grad f_e with
// that joint's column and entry removed (and agrees with the full one when grad f_e is in
// the row space anyway).
#pragma once

#include <Eigen/Core>

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/task_vector.hpp"

namespace csef::fields {

/// Default damping lambda (m): 1 mm, against singular values of ~0.1-1 m for human arms,
/// so the bias away from singularities is below 1e-4 relative.
inline constexpr double kDefaultTsefDamping = 1e-3;

/// grad F_e (field units per m) from J (m/rad, task_dim x dof), grad f_e(q*) (field units
/// per rad) and lambda (m). `frozen_joint` (or -1) is a joint held at its limit: its column
/// and gradient entry are dropped.
TaskVector tsef_gradient(const TaskJacobian& jacobian, const JointVector& grad_q,
                         double lambda = kDefaultTsefDamping, int frozen_joint = -1) noexcept;

}  // namespace csef::fields
