// The co-carrying scenario of `csef simulate` (cmd_simulate_cocarrying.cpp), called by
// run_simulate when the config's scenario is cocarrying.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

namespace csef::cli {

/// Runs every trial of the cocarrying config at `config_path` into `dir`; the exit code.
int run_simulate_cocarrying(const std::string& config_path, const std::filesystem::path& dir,
                            bool figures, std::ostream& out, std::ostream& err);

}  // namespace csef::cli
