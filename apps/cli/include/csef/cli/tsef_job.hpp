// A task-space (TSEF) bake job: the config's model, subject and analytic CSEF projected
// through forward kinematics onto a task-space grid (baker/bake_tsef.hpp), assembled into a
// kind "tsef" field file (value, gradient, q_star, branch_count, runner_up, reachable, branch_switch).
#pragma once

#include <string>
#include <vector>

#include "csef/baker/bake_tsef.hpp"
#include "csef/cli/bake_config.hpp"
#include "csef/formats/field_file.hpp"

namespace csef::cli {

struct TsefProduct {
  std::string path;
  fields::Side side = fields::Side::Right;
  formats::FieldFile file;
  baker::TsefBakeStats stats;
};

/// The grid over the definition's reach box with voxel centres at (k + 1/2) h (k integer)
/// in the task frame, so that every voxel is an OctoMap cell of resolution h.
Result<baker::GridSpec> octomap_aligned_grid(const fields::TsefDefinition& def, double spacing);

/// The TSEF definition of one arm of a config.
Result<fields::TsefDefinition> tsef_definition(const BakeConfig& config, fields::Side side);

/// Bakes every arm of a kind-tsef config in memory. Errors are one line.
Result<std::vector<TsefProduct>> tsef_job(const BakeConfig& config, const std::string& output,
                                          const baker::TsefBakeOptions& options);

/// The file image of a baked TSEF (docs/formats.md, kind tsef).
formats::FieldFile make_tsef_file(const BakeConfig& config, fields::Side side,
                                  const baker::TsefBake& bake);

}  // namespace csef::cli
