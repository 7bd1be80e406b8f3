// BakeConfig: one bake job (a subject, a task, a field definition, a grid, an output)
// read from an INI file in Boost.Program_options' config-file format. See configs/ and
// docs/configs.md for every section and key.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "csef/fields/csef.hpp"
#include "csef/fields/model_info.hpp"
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

struct BakeConfig {
  std::string path;  ///< the config file as given
  std::string text;  ///< its full text, recorded in the baked file
  std::string kind = "csef";
  std::string model;  ///< "planar2" or "upper_limb4"
  SubjectConfig subject;
  std::string task = "default";
  fields::CsefDefinition csef;
  std::vector<int> points;      ///< per-axis node counts
  bool store_gradient = true;
  std::string output;           ///< output file path, "" if the config names none
};

/// Reads and checks a config. Every error is one line naming the file, the key and the
/// value: "configs/x.ini: task.epsilon = 'abc': 'abc' is not a number".
Result<BakeConfig> load_bake_config(const std::string& path);

/// The kinematic model description (joint names, limits) for a config's model and subject.
Result<fields::ModelInfo> model_info(const BakeConfig& config);

}  // namespace csef::cli
