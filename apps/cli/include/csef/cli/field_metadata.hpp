// The bridge between a bake (config + model + sampled grid) and the self-describing file:
// which metadata attributes a CSEF file carries, and how `csef verify` rebuilds the analytic
// field from them. The attribute names are the schema's (docs/formats.md).
#pragma once

#include "csef/baker/bake_csef.hpp"
#include "csef/cli/bake_config.hpp"
#include "csef/fields/csef.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/version.hpp"

namespace csef::cli {

/// Tool version written into every file: project()'s, from csef/runtime/version.hpp.
inline constexpr const char* kToolVersion = csef::kVersion;

/// What one bake of a config actually used (per arm; q_opt may come from the assessor).
struct BakeDescription {
  fields::ModelInfo model;
  fields::Side side = fields::Side::Right;
  fields::CsefDefinition csef;  ///< the region used (ignored for assessor regions but q_opt)
  bool from_assessor = false;   ///< Omega = {surrogate <= tau}
};

/// Assembles the file image of a joint-space bake: axes named after the joints (rad),
/// value (and gradient) layers, and the metadata attributes.
formats::FieldFile make_csef_file(const BakeConfig& config, const BakeDescription& used,
                                  baker::BakedField baked);

/// The RULA options recorded in a file (attributes rula_*), for verify and score.
Result<fields::RulaOptions> rula_options_from_file(const formats::FieldFile& file);

/// Rebuilds the analytic CSEF definition from a file's metadata (region, q_opt, epsilon,
/// box corners, weights, signed). Errors name the missing or malformed attribute.
/// `dof` is the joint count of the field (the grid's dimension for a csef file, the model's
/// for a tsef file); <= 0 takes the grid's dimension.
Result<fields::CsefDefinition> csef_from_file(const formats::FieldFile& file, int dof = 0);

/// Reads a numeric array / string / integer attribute; errors name it.
Result<std::vector<double>> numbers_attribute(const formats::FieldFile& file,
                                              const std::string& name);
Result<std::string> string_attribute(const formats::FieldFile& file, const std::string& name);

/// Appends what made a file: tool, tool_version, created_utc, config_file, config_text.
void append_provenance(std::vector<formats::Attribute>& attributes, const BakeConfig& config);

/// Current UTC time as ISO 8601 ("2026-12-12T13:45:00Z").
std::string utc_now();

}  // namespace csef::cli
