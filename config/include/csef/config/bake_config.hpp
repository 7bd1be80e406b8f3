// A bake config (an INI file in Boost.Program_options' config-file format, see configs/ and
// docs/configs.md for every section and key) read into the library's bake definition,
// baker::BakeJob, and nothing more: [subject] is a fields::Subject, task.region = assessor or
// task.q_opt = assessor a baker::AssessorRegion. The `csef` tool and the Python module read
// configs through this one function, so both report the same errors.
#pragma once

#include <string>

#include "csef/baker/bake_job.hpp"
#include "csef/runtime/result.hpp"

namespace csef::config {

/// Reads and checks a config. Every error is one line naming the file, the key and the
/// value: "configs/x.ini: task.epsilon = 'abc': 'abc' is not a number". Not real-time safe
/// (reads the file, allocates).
Result<baker::BakeJob> load_bake_config(const std::string& path);

}  // namespace csef::config
