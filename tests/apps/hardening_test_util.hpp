// The fixtures of the hardening tests (test_hardening*.cpp, docs/hardening.md): the small
// bake configs they damage or fill, reading a file whole, the check that no hidden temporary
// stayed behind, a scoped environment variable, and running the csef tool as a child
// process (for what only the kernel measures, its peak resident size).
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace csef::test {

/// A planar2 field of `kind` (csef or tsef) on the ball region about the paper's q_opt, with
/// `grid` (the [grid] section's lines and anything after).
inline std::string hardening_planar_config(const std::string& kind, const std::string& grid) {
  return "[field]\nkind = " + kind +
         "\nmodel = planar2\n[subject]\nname = t\n[task]\nname = t\nregion = ball\n"
         "q_opt = pi/4, -pi/3\nepsilon = 0.5\nweights = 1, 1\n" +
         grid;
}

/// A planar2 CSEF of 21 x 21 nodes: bakes in milliseconds.
inline const std::string kHardeningPlanarConfig =
    hardening_planar_config("csef", "[grid]\npoints = 21, 21\n");

/// A field of `kind` of the 4-DoF right arm (1.75 m) about the point q_opt = (0, 0, 0, pi/6),
/// with `grid` (the [grid] section's lines and anything after).
inline std::string hardening_arm4_config(const std::string& kind, const std::string& grid) {
  return "[field]\nkind = " + kind +
         "\nmodel = upper_limb4\n[subject]\nname = t\nheight = 1.75\narm = right\n[task]\n"
         "name = t\nregion = point\nq_opt = 0, 0, 0, pi/6\nweights = 1, 1, 1, 2\n" +
         grid;
}

/// A TSEF of the 4-DoF right arm with both OctoMap trees, on a grid of `spacing` (m).
inline std::string hardening_tsef4_config(const std::string& spacing) {
  return hardening_arm4_config(
      "tsef", "p0 = 0, 0, 0\n[grid]\nspacing = " + spacing + "\n[output]\noctomap = true\n");
}

/// The bytes of the file at `path` ("" when it cannot be read).
inline std::string hardening_read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// No hidden staging, scratch or backup file (".<name>.tmp.<pid>.<n>") is left in `dir`.
inline void hardening_no_temporaries(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    INFO(e.path());
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
  }
}

/// Sets an environment variable for one scope (the figure scripts read CSEF_PYTHON).
class HardeningEnv {
 public:
  HardeningEnv(std::string name, const std::string& value) : name_(std::move(name)) {
    ::setenv(name_.c_str(), value.c_str(), 1);
  }
  ~HardeningEnv() { ::unsetenv(name_.c_str()); }
  HardeningEnv(const HardeningEnv&) = delete;
  HardeningEnv& operator=(const HardeningEnv&) = delete;

 private:
  std::string name_;
};

/// How a child csef ended: its wait status and the kernel's count of its peak resident size.
struct HardeningChild {
  int status = -1;       ///< from wait4 (WIFEXITED, WEXITSTATUS); -1 when it did not start
  long max_rss_kib = 0;  ///< ru_maxrss: KiB on Linux
};

/// Runs the built tool (build/apps/csef) with `args` as a child process, its stdout and
/// stderr to the file `log`, and waits for it.
inline HardeningChild hardening_run_child(const std::vector<std::string>& args,
                                          const std::string& log) {
  const std::string exe = std::string(CSEF_BINARY_DIR) + "/apps/csef";
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  HardeningChild c;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return c;
  struct rusage usage {};
  if (::wait4(pid, &c.status, 0, &usage) == pid) c.max_rss_kib = usage.ru_maxrss;
  return c;
}

}  // namespace csef::test
