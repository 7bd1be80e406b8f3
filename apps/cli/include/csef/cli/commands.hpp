// The `csef` subcommands. Each takes its arguments (without the program and subcommand
// names) and the streams to write to, and returns the process exit code: 0 on success,
// 1 on a failed check (verify), 2 on bad input (one line on `err` naming the culprit).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace csef::cli {

using Args = std::vector<std::string>;

int run_bake(const Args& args, std::ostream& out, std::ostream& err);
int run_inspect(const Args& args, std::ostream& out, std::ostream& err);
int run_query(const Args& args, std::istream& in, std::ostream& out, std::ostream& err);
int run_verify(const Args& args, std::ostream& out, std::ostream& err);
int run_slice(const Args& args, std::ostream& out, std::ostream& err);
int run_score(const Args& args, std::ostream& out, std::ostream& err);
int run_assess(const Args& args, std::ostream& out, std::ostream& err);
int run_plan(const Args& args, std::ostream& out, std::ostream& err);
int run_experiment(const Args& args, std::ostream& out, std::ostream& err);
/// Built with csef::sim only (CSEF_HAVE_SIM).
int run_simulate(const Args& args, std::ostream& out, std::ostream& err);

/// Dispatches argv to a subcommand; prints usage for --help or no arguments.
int run_main(int argc, const char* const* argv, std::istream& in, std::ostream& out,
             std::ostream& err);

/// Exit codes.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace csef::cli
