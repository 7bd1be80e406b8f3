// The names of the metadata a baked field file carries (root attributes and the extra layers
// of a TSEF), next to the HDF5 schema that stores them (csef::formats, docs/formats.md). The
// attributes a kinematic model records are the model's parameter names
// (fields::ModelParameters, e.g. "upper_arm_length_m", "arm", "link_lengths_m").
#pragma once

#include "csef/formats/schema.hpp"

namespace csef::metadata {

// What the field is.
inline constexpr const char* kFieldDefinition = "field_definition";
// The model.
inline constexpr const char* kModel = "model";
inline constexpr const char* kModelDof = "model_dof";
inline constexpr const char* kJointNames = "joint_names";
inline constexpr const char* kJointLongNames = "joint_long_names";
inline constexpr const char* kJointLower = "joint_lower";  ///< rad
inline constexpr const char* kJointUpper = "joint_upper";  ///< rad
// The subject and the task.
inline constexpr const char* kSubject = "subject";
inline constexpr const char* kSubjectHeight = "subject_height_m";
inline constexpr const char* kTask = "task";
inline constexpr const char* kTaskTargets = "task_targets_m";
// The region and the metric.
inline constexpr const char* kRegion = "region";  ///< "point", "ball", "box" or "assessor"
inline constexpr const char* kQOpt = "q_opt";
inline constexpr const char* kQOptSource = "q_opt_source";
inline constexpr const char* kEpsilon = "epsilon";
inline constexpr const char* kBoxLower = "box_lower";
inline constexpr const char* kBoxUpper = "box_upper";
inline constexpr const char* kWeights = "weights";
inline constexpr const char* kSigned = "signed";
inline constexpr const char* kGridSpacing = "grid_spacing";
// An assessor's region.
inline constexpr const char* kAssessor = "assessor";
inline constexpr const char* kAssessorDefinition = "assessor_definition";
inline constexpr const char* kTau = "tau";
inline constexpr const char* kRulaThresholds = "rula_thresholds";
inline constexpr const char* kRulaInputs = "rula_inputs";
// A TSEF.
inline constexpr const char* kP0 = "p0";
inline constexpr const char* kPenalty = "penalty";
inline constexpr const char* kQFill = "q_fill";
inline constexpr const char* kDamping = "damping_lambda_m";
inline constexpr const char* kSwivelSamples = "swivel_samples";
inline constexpr const char* kMaxFkError = "max_fk_error_m";
// Provenance.
inline constexpr const char* kTool = "tool";
inline constexpr const char* kToolVersionName = "tool_version";
inline constexpr const char* kCreatedUtc = "created_utc";
inline constexpr const char* kConfigFile = "config_file";
inline constexpr const char* kConfigText = "config_text";

// The extra layers of a TSEF file.
inline constexpr const char* kLayerQStar = "q_star";
inline constexpr const char* kLayerBranchCount = "branch_count";
inline constexpr const char* kLayerRunnerUp = "runner_up";
/// "reachable": the schema's name (the OctoMap trees of csef::formats read and write it too).
inline constexpr const char* kLayerReachable = formats::schema::kReachableLayer;
inline constexpr const char* kLayerBranchSwitch = "branch_switch";

}  // namespace csef::metadata
