// A bake job to field-file images in one call: every arm of a resolved baker::BakeJob
// (baker/resolved_job.hpp) baked in memory (baker/bake_job.hpp) and assembled with its
// metadata (csef_file.hpp, tsef_file.hpp).
// Nothing is written: the caller writes each image (formats::write_field), so a failed bake
// of a two-arm job writes nothing.
#pragma once

#include <string>
#include <vector>

#include "csef/baker/bake_job.hpp"
#include "csef/baker/resolved_job.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::metadata {

struct BakeProduct {
  std::string path;  ///< where it is to be written
  fields::Side side = fields::Side::Right;
  formats::FieldFile file;
  baker::BakeStats stats;
};

struct TsefProduct {
  std::string path;
  fields::Side side = fields::Side::Right;
  formats::FieldFile file;
  baker::TsefBakeStats stats;
};

/// "out/x.h5" for one arm; "out/x_right.h5" / "out/x_left.h5" when the job bakes both.
std::string arm_output_path(const std::string& path, fields::Side side, bool several);

/// Bakes every arm of a resolved kind-csef job into file images for `output`. Errors are one
/// line.
Result<std::vector<BakeProduct>> csef_job_files(const baker::ResolvedJob& job,
                                                const std::string& output,
                                                const baker::BakeOptions& options);
/// baker::resolve_job(job), then the above: errors of either.
Result<std::vector<BakeProduct>> csef_job_files(const baker::BakeJob& job,
                                                const std::string& output,
                                                const baker::BakeOptions& options);

/// Bakes every arm of a resolved kind-tsef job into file images for `output`. Errors are one
/// line.
Result<std::vector<TsefProduct>> tsef_job_files(const baker::ResolvedJob& job,
                                                const std::string& output,
                                                const baker::TsefBakeOptions& options);
/// baker::resolve_job(job), then the above: errors of either.
Result<std::vector<TsefProduct>> tsef_job_files(const baker::BakeJob& job,
                                                const std::string& output,
                                                const baker::TsefBakeOptions& options);

}  // namespace csef::metadata
