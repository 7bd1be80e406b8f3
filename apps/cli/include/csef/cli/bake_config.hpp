// BakeConfig: one bake job read from an INI file. The reading lives in csef::config
// (csef/config/bake_config.hpp), shared with the Python module; the tool names it here.
#pragma once

#include "csef/baker/bake_job.hpp"
#include "csef/config/bake_config.hpp"
#include "csef/fields/subject.hpp"

namespace csef::cli {

using SubjectConfig = fields::Subject;
using AssessorConfig = baker::AssessorRegion;
using BakeConfig = baker::BakeJob;
using config::load_bake_config;

}  // namespace csef::cli
