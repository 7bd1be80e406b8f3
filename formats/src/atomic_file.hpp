// Atomic replacement of a file: write a temporary next to the target, then rename() it over
// the target. Readers see either the old file or the complete new one, never a partial one.
#pragma once

#include <string>

#include "csef/runtime/result.hpp"

namespace csef::formats::detail {

class AtomicFile {
 public:
  /// Chooses a temporary path ".<name>.tmp.<pid>.<counter>" in the target's directory (the
  /// same file system, so rename() is atomic). Fails, naming `target`, when that directory
  /// does not exist or `target` is a directory. Creates nothing yet.
  static Result<AtomicFile> prepare(const std::string& target);

  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /// Removes the temporary unless commit() succeeded.
  ~AtomicFile();

  /// Where the caller writes the new content (the caller creates the file).
  const std::string& temp_path() const noexcept { return temp_; }

  /// fsync()s the temporary, renames it over the target and fsync()s the directory (best
  /// effort), so the new file survives a crash once this returns. On failure the temporary
  /// is removed and the target is untouched. Errors are "<target>: <what>".
  Result<void> commit();

 private:
  AtomicFile(std::string target, std::string temp, std::string dir);

  std::string target_;
  std::string temp_;
  std::string dir_;
  bool armed_ = true;  // the temporary is ours to remove
};

}  // namespace csef::formats::detail
