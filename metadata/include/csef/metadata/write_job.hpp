// A bake job baked and written to disk in one call: the field files of every arm
// (job_files.hpp, formats::write_field) and, for a 3-D TSEF with job.octomap, its two OctoMap
// trees beside each file (formats/octomap_io.hpp). The `csef bake` command and the Python
// module's csef.bake() both write through it, so they write the same files and report the
// same errors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "csef/baker/bake_job.hpp"
#include "csef/baker/resolved_job.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::metadata {

/// One field file written by write_job, with what the bake measured.
struct WrittenField {
  std::string path;  ///< the HDF5 file written
  fields::Side side = fields::Side::Right;
  std::string kind;                      ///< "csef" or "tsef"
  std::vector<formats::AxisInfo> axes;   ///< the file's axes (rad or m)
  std::vector<std::string> trees;        ///< the OctoMap trees written beside it (.ot, .color.ot)
  std::optional<baker::BakeStats> csef;  ///< kind csef: nodes, inside Omega, threads, seconds
  std::optional<baker::TsefBakeStats> tsef;  ///< kind tsef: voxels, reachable, max FK error
};

/// "out/x.h5" -> "out/x.ot" (suffix ".ot") or "out/x.color.ot": the extension of the last
/// path component replaced by `suffix`, or `suffix` appended when it has none.
std::string with_suffix(const std::string& path, const std::string& suffix);

/// Bakes every arm of `job` (kind csef or tsef) and writes each to
/// arm_output_path(output, side, several arms). options.threads, quiet and max_memory apply
/// to both kinds; max_memory bounds the planned peak of the whole run (peak_memory.hpp: what
/// the process holds, the bakes, the files in memory) and a job above it is refused before
/// anything is baked; the gradient layer is stored when job.store_gradient (options.store_gradient
/// is ignored). Every arm is baked before the first file is written, and the product is
/// all-or-nothing: every file (all arms, and a TSEF's trees) is staged beside its target and
/// only then are all renamed into place (ProductFiles), so a failed bake or write leaves the
/// old product whole. A target that is a directory, device, FIFO or socket is refused.
/// Errors are one line (the bake's, prefixed with job.path, or the write's, naming the
/// target file). Not real-time safe.
Result<std::vector<WrittenField>> write_job(const baker::ResolvedJob& job,
                                            const std::string& output,
                                            const baker::BakeOptions& options);
/// baker::resolve_job(job), then the above: errors of either (a job that does not resolve is
/// refused with the resolution's error before its memory is planned).
Result<std::vector<WrittenField>> write_job(const baker::BakeJob& job, const std::string& output,
                                            const baker::BakeOptions& options);

}  // namespace csef::metadata
