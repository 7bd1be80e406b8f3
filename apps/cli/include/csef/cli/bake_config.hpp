// BakeConfig: one bake job (a subject, a task, a field definition, a grid, an output)
// read from an INI file in Boost.Program_options' config-file format. See configs/ and
// docs/configs.md for every section and key.
#pragma once

#include <string>

#include "csef/baker/bake_job.hpp"
#include "csef/fields/subject.hpp"
#include "csef/runtime/result.hpp"

namespace csef::cli {

/// A config is parsed into the library's bake definition and nothing more (docs/configs.md
/// for every section and key): [subject] is a fields::Subject, task.region = assessor or
/// task.q_opt = assessor an AssessorRegion.
using SubjectConfig = fields::Subject;
using AssessorConfig = baker::AssessorRegion;
using BakeConfig = baker::BakeJob;

/// Reads and checks a config. Every error is one line naming the file, the key and the
/// value: "configs/x.ini: task.epsilon = 'abc': 'abc' is not a number".
Result<BakeConfig> load_bake_config(const std::string& path);

}  // namespace csef::cli
