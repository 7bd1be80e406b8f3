// Figures are drawn by matplotlib scripts in tools/ (python3, numpy, matplotlib, Agg
// backend) that read the CSV files the commands write. This finds a script and runs it.
#pragma once

#include <string>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::study {

/// The path of tools/<name>: $CSEF_TOOLS_DIR, else <executable dir>/../share/csef/tools (an
/// installed tree), else the source tree the program was built from. Error: one line.
Result<std::string> find_tool(const std::string& name);

/// The path of <folder>/<name> shipped with csef (folder "configs" or "tools"): as
/// find_tool, with $CSEF_<FOLDER>_DIR and share/csef/<folder>.
Result<std::string> find_shipped(const std::string& folder, const std::string& name);

/// Runs `python3 tools/<name> args...` ($CSEF_PYTHON, else /usr/bin/python3 when present,
/// else python3 on PATH). Error: one line -- python3 or matplotlib missing, or the script's
/// last line of output when it fails.
Result<void> run_figure_script(const std::string& name, const std::vector<std::string>& args);

}  // namespace csef::study
