// BakeConfig: one bake job (a subject, a task, a field definition, a grid, an output)
// read from an INI file in Boost.Program_options' config-file format. See configs/ and
// docs/configs.md for every section and key.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "csef/fields/csef.hpp"
#include "csef/fields/model_info.hpp"
#include "csef/fields/rula_options.hpp"
#include "csef/fields/upper_limb.hpp"
#include "csef/runtime/result.hpp"

namespace csef::cli {

struct SubjectConfig {
  std::string name = "default";
  double height = 1.75;                  ///< m; segment lengths from Winter's fractions
  std::optional<double> upper_arm;       ///< m, overrides the height-based L1
  std::optional<double> forearm;         ///< m, overrides the height-based L2 (to mid-hand)
  fields::Side side = fields::Side::Right;
  std::optional<fields::JointVector> lower;  ///< rad, per-subject joint limits
  std::optional<fields::JointVector> upper;  ///< rad

  fields::ArmSegments segments() const noexcept;
};

/// An ergonomic region from an assessor: Omega = {q : score(q) <= tau}.
struct AssessorConfig {
  std::string name = "rula";  ///< the only assessor so far: RULA's differentiable surrogate
  double tau = 3.0;           ///< score threshold (RULA grand score units, 1..7)
  fields::RulaOptions rula;   ///< the RULA inputs the 4-DoF model does not have
};

struct BakeConfig {
  std::string path;  ///< the config file as given
  std::string text;  ///< its full text, recorded in the baked file
  std::string kind = "csef";
  std::string model;  ///< "planar2" or "upper_limb4"
  SubjectConfig subject;
  std::string task = "default";
  fields::CsefDefinition csef;
  /// Set when task.region = assessor: csef.region is then unused and the field is the
  /// distance transform of the assessor's region (csef.weights and signed_inside still apply).
  std::optional<AssessorConfig> assessor;
  bool region_from_assessor = false;  ///< task.region = assessor
  bool q_opt_from_assessor = false;  ///< task.q_opt = assessor: the surrogate's minimum
  std::vector<fields::Side> arms;    ///< one bake per arm (subject.arm = both: right, left)
  std::vector<double> targets;       ///< task.targets: task-space points (m), 3 per point
  std::vector<int> points;      ///< per-axis node counts (kind csef)
  double spacing = 0.0;         ///< task-space voxel size (m, kind tsef)
  std::vector<double> p0;       ///< shoulder origin in the task frame (m, kind tsef)
  bool octomap = true;          ///< kind tsef, 3-D: also write the two OctoMap trees
  bool store_gradient = true;
  std::string output;           ///< output file path, "" if the config names none
};

/// Reads and checks a config. Every error is one line naming the file, the key and the
/// value: "configs/x.ini: task.epsilon = 'abc': 'abc' is not a number".
Result<BakeConfig> load_bake_config(const std::string& path);

/// The kinematic model description (joint names, limits) for a config's model and subject,
/// for `side` (the subject's first arm by default).
Result<fields::ModelInfo> model_info(const BakeConfig& config);

/// The 4-DoF model of a config's subject for one arm, with the subject's joint limits.
fields::UpperLimb4 upper_limb(const BakeConfig& config, fields::Side side);

}  // namespace csef::cli
