// Reading and writing the csef HDF5 schema (docs/formats.md).
#pragma once

#include <cstdint>
#include <string>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/any_grid.hpp"
#include "csef/runtime/result.hpp"

namespace csef::formats {

struct WriteOptions {
  int deflate_level = 6;  ///< 0..9; shuffle is always applied before deflate
};

/// Writes `field` to `path` atomically: a temporary file in the same directory is written,
/// flushed and closed, then renamed over `path`. On any failure the temporary is removed
/// and `path` is untouched. Adds the schema attributes (csef_schema, csef_schema_version,
/// kind) and a checksum per layer. Validates `field` first (consistent sizes, finite data).
Result<void> write_field(const std::string& path, const FieldFile& field,
                         const WriteOptions& options = {});

/// Reads and validates a file written by write_field. Errors name the path and the fault:
/// missing file, not HDF5, truncated, wrong schema or version, wrong dimension count, axes
/// that do not match the data, non-finite values, checksum mismatch. Never throws.
Result<FieldFile> read_field(const std::string& path);

/// Sizes for `csef inspect`.
struct FileSizes {
  std::uint64_t file_bytes = 0;  ///< size on disk
  std::uint64_t raw_bytes = 0;   ///< uncompressed bytes of all layers
};
Result<FileSizes> file_sizes(const std::string& path);

/// Builds the runtime grid from the "value" layer (and "gradient" when present).
Result<runtime::AnyGrid> to_runtime_grid(const FieldFile& field);

}  // namespace csef::formats
