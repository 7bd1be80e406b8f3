// The metadata of a joint-space (kind "csef") field file: how a bake becomes a
// self-describing file image, and how `csef verify` or a program rebuilds the analytic field
// from it. Attribute names: attribute_names.hpp; the layout: docs/formats.md.
#pragma once

#include "csef/baker/bake_job.hpp"
#include "csef/fields/csef.hpp"
#include "csef/fields/rula_options.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::metadata {

/// The file image of one baked arm of a kind-csef job: axes named after the joints (rad),
/// value (and gradient) layers, and the metadata attributes.
formats::FieldFile make_csef_file(const baker::BakeJob& job, baker::CsefArmBake bake);

/// The RULA options recorded in a file (attributes rula_*), for verify and score.
Result<fields::RulaOptions> rula_options_from_file(const formats::FieldFile& file);

/// Rebuilds the analytic CSEF definition from a file's metadata (region, q_opt, epsilon,
/// box corners, weights, signed). Errors name the missing or malformed attribute.
/// `dof` is the joint count of the field (the grid's dimension for a csef file, the model's
/// for a tsef file); <= 0 takes the grid's dimension.
Result<fields::CsefDefinition> csef_from_file(const formats::FieldFile& file, int dof = 0);

}  // namespace csef::metadata
