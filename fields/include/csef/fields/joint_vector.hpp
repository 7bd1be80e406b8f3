// Fixed-capacity Eigen vectors for 1..7 joints: dynamic size, inline storage, so that
// evaluating a field never touches the heap (the baker calls it millions of times).
#pragma once

#include <Eigen/Core>

namespace csef::fields {

inline constexpr int kMaxDof = 7;

/// A joint-space vector (rad for angles), 1..7 entries, no heap allocation.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;

}  // namespace csef::fields
