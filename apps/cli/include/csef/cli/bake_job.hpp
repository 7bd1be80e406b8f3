// One bake job: a config becomes one field file per arm (subject.arm = both bakes the
// right arm and the left arm, mirrored), each from the analytic CSEF or from the assessor's
// region through the distance transform.
#pragma once

#include <string>
#include <vector>

#include "csef/baker/bake_csef.hpp"
#include "csef/cli/bake_config.hpp"
#include "csef/formats/field_file.hpp"

namespace csef::cli {

struct BakeProduct {
  std::string path;  ///< where it is to be written
  fields::Side side = fields::Side::Right;
  formats::FieldFile file;
  baker::BakeStats stats;
};

/// "out/x.h5" for one arm; "out/x_right.h5" / "out/x_left.h5" when the job bakes both.
std::string arm_output_path(const std::string& path, fields::Side side, bool several);

/// Bakes every field of `config` in memory (nothing is written). Errors are one line.
Result<std::vector<BakeProduct>> bake_job(const BakeConfig& config, const std::string& output,
                                          const baker::BakeOptions& options);

/// The level function of the RULA surrogate region: surrogate(q) - tau.
double rula_level(const fields::UpperLimb4& arm, const AssessorConfig& assessor,
                  const fields::JointVector& q) noexcept;

}  // namespace csef::cli
