// Fixed-capacity Eigen types of task space (m): points of at most three coordinates and the
// task-by-joint Jacobians of the kinematic models, with inline storage so that FK, IK and
// the TSEF never touch the heap.
#pragma once

#include <Eigen/Core>

#include "csef/fields/joint_vector.hpp"

namespace csef::fields {

inline constexpr int kMaxTaskDim = 3;

/// A task-space vector (m), 1..3 entries, no heap allocation.
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxTaskDim, 1>;
/// A task-by-joint Jacobian (m/rad), no heap allocation.
using TaskJacobian =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxTaskDim, kMaxDof>;

}  // namespace csef::fields
