// Reading and writing the generic metadata of a field file: typed attribute reads whose
// errors name the attribute, the model a file records (fields::ModelParameters stored as
// attributes of the same names), and provenance. Attribute names: attribute_names.hpp.
#pragma once

#include <string>
#include <vector>

#include "csef/baker/bake_job.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"
#include "csef/runtime/version.hpp"

namespace csef::metadata {

/// Tool version written into every file: project()'s, from csef/runtime/version.hpp.
inline constexpr const char* kToolVersion = csef::kVersion;

/// Reads a numeric array (a scalar is one number) / string attribute; errors name it
/// ("attribute 'x' is missing", "attribute 'x' is not numeric").
Result<std::vector<double>> numbers_attribute(const formats::FieldFile& file,
                                              const std::string& name);
Result<std::string> string_attribute(const formats::FieldFile& file, const std::string& name);

/// A file's attributes as model parameters (every string or numeric attribute), for
/// fields::ModelEntry::from_parameters.
fields::ModelParameters model_parameters_from_file(const formats::FieldFile& file);

/// The model recorded in a file, for every registered model: attribute 'model' names it (the
/// registry), 'joint_lower' and 'joint_upper' (rad) and its parameters rebuild it; a csef
/// file of a model not sized by the subject records no parameters, and the model is the
/// registry's fixed one with the file's limits. Errors (one line) name the attribute.
Result<fields::ArmModel> arm_from_file(const formats::FieldFile& file);

/// Appends the model's parameters as attributes of the same names, after the subject's
/// height (m) for a model sized by the subject.
void append_model(std::vector<formats::Attribute>& attributes, const baker::BakeJob& job,
                  const fields::ArmModel& model);

/// Appends named values (model or region parameters) as attributes of the same names.
void append_parameters(std::vector<formats::Attribute>& attributes,
                       const fields::ModelParameters& parameters);

/// Appends what made a file: tool, tool_version, created_utc, config_file, config_text
/// (the job's path and text).
void append_provenance(std::vector<formats::Attribute>& attributes, const baker::BakeJob& job);

/// Current UTC time as ISO 8601 ("2026-12-12T13:45:00Z").
std::string utc_now();

}  // namespace csef::metadata
