// Fixed-capacity Eigen vectors for 1..7 joints: dynamic size, inline storage, so that
// evaluating a field never touches the heap (the baker calls it millions of times).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "csef/runtime/max_dim.hpp"

namespace csef::fields {

/// Joint count limit: the runtime's, so that every joint space can be baked and loaded.
inline constexpr int kMaxDof = runtime::kMaxDim;

/// A joint-space vector (rad for angles), 1..7 entries, no heap allocation.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;

/// The entries of v as a std::vector (for files and messages).
inline std::vector<double> to_std_vector(const JointVector& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

/// A JointVector from at most kMaxDof numbers (the caller checks the size).
inline JointVector to_joint_vector(const std::vector<double>& v) {
  JointVector j(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) j[static_cast<Eigen::Index>(i)] = v[i];
  return j;
}

}  // namespace csef::fields
