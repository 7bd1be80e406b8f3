// The metadata of a task-space (kind "tsef") field file: value, gradient, q_star,
// branch_count, runner_up, reachable and branch_switch layers, and the TSEF definition
// (model, subject, limits, CSEF, p0, penalty) as attributes (docs/formats.md, kind tsef).
#pragma once

#include "csef/baker/bake_job.hpp"
#include "csef/fields/tsef.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::metadata {

/// The file image of one baked arm of a kind-tsef job.
formats::FieldFile make_tsef_file(const baker::BakeJob& job, const baker::TsefArmBake& bake);

/// The TSEF definition recorded in a file (model, subject, limits, CSEF, p0, penalty).
Result<fields::TsefDefinition> tsef_definition_from_file(const formats::FieldFile& file);

}  // namespace csef::metadata
