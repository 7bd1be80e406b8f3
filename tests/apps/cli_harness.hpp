// Runs `csef` subcommands in-process with captured streams, and gives each test a clean
// scratch directory in the build tree.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "csef/cli/commands.hpp"

namespace csef::test {

struct Run {
  int code = -1;
  std::string out;
  std::string err;
};

inline Run csef_run(std::vector<std::string> args, const std::string& stdin_text = "") {
  args.insert(args.begin(), "csef");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::istringstream in(stdin_text);
  std::ostringstream out, err;
  Run r;
  r.code = cli::run_main(static_cast<int>(argv.size()), argv.data(), in, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(CSEF_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

inline std::string source_path(const std::string& relative) {
  return (std::filesystem::path(CSEF_SOURCE_DIR) / relative).string();
}

/// Number of lines in s.
inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace csef::test
