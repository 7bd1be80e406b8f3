// Progress: a one-line progress bar with rate and ETA on stderr, shown only when stderr is
// a terminal and the user did not ask for quiet. Safe to advance from several threads.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace csef::baker {

class Progress {
 public:
  /// `total` work units (e.g. nodes); `enabled` false prints nothing.
  Progress(std::string label, std::uint64_t total, bool enabled);
  /// Shown when stderr is a terminal and `quiet` is false.
  static bool should_show(bool quiet) noexcept;

  /// Adds `units` done; redraws at most ~10 times a second.
  void advance(std::uint64_t units);
  /// Draws the final state and ends the line.
  void finish();

 private:
  void draw(std::uint64_t done, bool final);

  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex draw_mutex_;
};

}  // namespace csef::baker
