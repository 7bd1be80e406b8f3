// A bake config (an INI file in Boost.Program_options' config-file format, see configs/ and
// docs/configs.md for every section and key) read into the library's bake definition,
// baker::BakeJob, and nothing more: [subject] is a fields::Subject, task.region = assessor or
// task.q_opt = assessor a baker::AssessorRegion; load_job also resolves it once
// (baker::ResolvedJob) for the stages after it. The `csef` tool and the Python module read
// configs through this one function, so both report the same errors.
#pragma once

#include <string>

#include "csef/baker/bake_job.hpp"
#include "csef/baker/resolved_job.hpp"
#include "csef/runtime/result.hpp"

namespace csef::config {

/// Reads and checks a config. Every error is one line naming the file, the key and the
/// value: "configs/x.ini: task.epsilon = 'abc': 'abc' is not a number". Not real-time safe
/// (reads the file, allocates).
Result<baker::BakeJob> load_bake_config(const std::string& path);

/// Reads and checks a config as load_bake_config does, then resolves it once
/// (baker::resolve_job: the kind and region as enums, every arm's model, definition and grid
/// built), for every later stage (metadata::write_job, csef_job_files, tsef_job_files) to
/// take. Errors: load_bake_config's, then the resolution's (one line, prefixed with the
/// path). Not real-time safe.
Result<baker::ResolvedJob> load_job(const std::string& path);

}  // namespace csef::config
