// An output folder whose files appear together: each file is staged beside its target and
// all are renamed into place by commit() (metadata::ProductFiles), so a study that fails
// leaves the folder as it was; a folder this run created is removed again when nothing was
// committed into it.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>

#include "csef/metadata/product_files.hpp"
#include "csef/runtime/result.hpp"

namespace csef::study {

/// Error "<dir>: exists and is not a folder" when `dir` exists as anything but a folder.
Result<void> check_output_folder(const std::filesystem::path& dir);

class OutputFolder {
 public:
  /// Creates `dir` when missing. Error: "<dir>: cannot create the output folder".
  static Result<std::unique_ptr<OutputFolder>> open(const std::filesystem::path& dir);

  /// dir / name.
  std::string file(const std::string& name) const { return (guard_.dir / name).string(); }
  /// Stages dir / name and writes `text` there (renamed into place by commit()).
  Result<void> write(const std::string& name, const std::string& text);
  /// Stages each dir / name for a step that writes the staged paths itself (a figure script).
  Result<void> stage(std::initializer_list<const char*> names);
  /// Renames every staged file into place. Errors name the target.
  Result<void> commit();

 private:
  explicit OutputFolder(const std::filesystem::path& dir, bool created);
  // Declared before `files`, so destroyed after it: the staged files are gone by then and a
  // folder this run created is empty again unless the run committed.
  struct NewFolderGuard {
    std::filesystem::path dir;
    bool created = false;
    bool committed = false;
    ~NewFolderGuard();
  } guard_;

 public:
  metadata::ProductFiles files;  ///< the staging of every file (staged_path, in_target_terms)
};

}  // namespace csef::study
