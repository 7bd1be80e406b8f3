// All-or-nothing for a product's several files (a TSEF's .h5, .ot and .color.ot; a bimanual
// bake's _right and _left): every file is first written, atomically, under a hidden staging
// name beside its target; only when all are written are they renamed into place, and a
// rename that fails puts the earlier targets back as they were. Readers never see a new .h5
// beside old trees, and a failed or killed bake leaves the old product whole.
#pragma once

#include <string>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::metadata {

class ProductFiles {
 public:
  ProductFiles() = default;
  ProductFiles(const ProductFiles&) = delete;
  ProductFiles& operator=(const ProductFiles&) = delete;
  /// Removes every staged file not committed.
  ~ProductFiles();

  /// Registers `target` and returns the path to write it to: ".<name>.tmp.<pid>.<n>" in the
  /// target's directory (the pattern whose files are removed once their pid is dead). Fails
  /// when its directory does not exist, when the target is a directory, a device, a FIFO or
  /// a socket, or when it is registered twice.
  Result<std::string> stage(const std::string& target);

  /// The staging path of a target registered with stage() (empty when it was not): where a
  /// later step reads a file written earlier in the same product, before commit().
  std::string staged_path(const std::string& target) const;

  /// A hidden path ".<name>.tmp.<pid>.<n>" beside `beside` for an intermediate file that is
  /// never renamed into place (e.g. the CSV a figure is drawn from): removed by the
  /// destructor, committed or not, and by the next write of `beside` if the process dies.
  std::string scratch(const std::string& beside);

  /// fsync()s every staged file, then renames each over its target. On a failure the targets
  /// renamed so far get their old files back (or are removed if they had none). Errors "<target>:
  /// <what>".
  Result<void> commit();

  /// `message` with every staging path replaced by its target, so that a writer's error
  /// names the file the user asked for.
  std::string in_target_terms(std::string message) const;

 private:
  struct Entry {
    std::string target, staged, backup;
    bool had_old = false;
  };
  std::vector<Entry> entries_;
  std::vector<std::string> scratch_;
  bool committed_ = false;
};

}  // namespace csef::metadata
