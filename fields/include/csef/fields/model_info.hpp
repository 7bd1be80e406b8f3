// ModelInfo: what the baker and the files need to know about a kinematic model without
// knowing its kinematics: its name, joints and joint limits.
#pragma once

#include <string>
#include <vector>

#include "csef/fields/joint_vector.hpp"

namespace csef::fields {

struct ModelInfo {
  std::string name;                          ///< the model's registered name (model_registry.hpp)
  int dof = 0;                               ///< joint-space dimension
  int task_dim = 0;                          ///< task-space dimension of the end point (2 or 3)
  std::vector<std::string> joint_names;      ///< short names, also HDF5 axis names ("q1"...)
  std::vector<std::string> joint_long_names; ///< human-readable names
  JointVector lower;                         ///< joint lower limits, rad
  JointVector upper;                         ///< joint upper limits, rad
};

}  // namespace csef::fields
