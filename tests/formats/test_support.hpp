// Shared helpers for the formats tests: scratch directories and sample fields.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "csef/formats/field_file.hpp"

namespace csef::formats::test {

/// A fresh directory under the build tree, removed with its contents on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// path() / name as a string.
  std::string file(const std::string& name) const;
  /// Names of all entries (including hidden ones), sorted.
  std::vector<std::string> entries() const;

 private:
  std::filesystem::path path_;
};

/// A field with the given axis counts: axes "q0".."q<D-1>", a "value" layer whose data
/// includes awkward floats (-0, subnormals, FLT_MAX), optionally a "gradient" (D components)
/// and an extra layer "q_star" with `extra_components` components (none when 0).
FieldFile make_field(const std::vector<int>& counts, bool with_gradient = true,
                     int extra_components = 3);

/// A small valid 2-D field (5 x 4 nodes, gradient, 3-component extra layer).
FieldFile small_field();

/// Requires `a` and `b` to be identical: all names, texts, attributes, axes bit for bit and
/// layer data bit for bit.
void require_identical(const FieldFile& a, const FieldFile& b);

/// Writes `text` to `path` (replacing it).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace csef::formats::test
