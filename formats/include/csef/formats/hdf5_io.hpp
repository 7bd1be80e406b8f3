// Reading and writing the csef HDF5 schema (docs/formats.md). Nothing here throws: every
// failure is a Result error of one line, "<path>: <what>". HDF5 itself stays private to the
// library (no HDF5 header is included here). The HDF5 library is used from the calling
// thread; concurrent calls are safe only with a thread-safe HDF5 build (Debian's is).
#pragma once

#include <cstdint>
#include <string>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/any_grid.hpp"
#include "csef/runtime/result.hpp"

namespace csef::formats {

struct WriteOptions {
  int deflate_level = 6;  ///< 0..9 (0: no deflate); shuffle is always applied before deflate
  /// Lossy mode, off at 0 (the default: floats stored exactly). > 0: every value is stored
  /// within quantize_error (field units) of the given one and gradient component k within
  /// quantize_error / h_k (h_k: axis k's spacing), by rounding to a power-of-two step, which
  /// deflate then compresses far better; extra layers stay exact. The bound is recorded in
  /// the root attribute "quantize_error" (float64). Reading is unchanged (docs/formats.md).
  double quantize_error = 0.0;
};

/// Writes `field` to `path` atomically: a temporary file ".<name>.tmp.<pid>.<n>" in the same
/// directory is written, flushed, fsync()ed and closed, then rename()d over `path`. On any
/// failure the temporary is removed and `path` is untouched (an existing file stays
/// loadable). Adds the schema attributes (csef_schema, csef_schema_version, kind,
/// Conventions, csef_axes, csef_layers) and a checksum per layer.
/// Fails, before touching the disk, when validate_field(field) fails, deflate_level is
/// outside 0..9 or quantize_error is negative or not finite; then when the directory of `path` does not exist or `path` is a directory;
/// then on any HDF5 or I/O error (disk full, permissions), with HDF5's reason appended.
/// A symlink at `path` is replaced, not followed. Not real-time safe (allocates, does I/O).
Result<void> write_field(const std::string& path, const FieldFile& field,
                         const WriteOptions& options = {});

/// Reads and validates a file written by write_field. Errors name the path and the fault:
/// missing file, not HDF5, truncated, wrong schema or version, wrong dimension count, axes
/// that do not match the data (coordinate count vs layer extent, non-increasing or unevenly
/// spaced coordinates), non-finite values, checksum mismatch, missing required layer or
/// attribute; finally validate_field runs on the result. The returned attributes are the
/// root attributes other than the reserved schema ones (schema::is_reserved_attribute), in
/// creation order. Axis min/max/count come from the first/last coordinate and their number.
/// Never throws (out of memory is an error too).
Result<FieldFile> read_field(const std::string& path);

/// Sizes and the header for `csef inspect`.
struct FileSizes {
  std::uint64_t file_bytes = 0;  ///< size of the file on disk, bytes
  std::uint64_t raw_bytes = 0;   ///< uncompressed bytes of all layers (elements x 4), bytes
  /// The file's csef_schema_version (kOldestSchemaVersion..kSchemaVersion), not the build's.
  std::int64_t schema_version = 0;
};
/// Reads only the header and dataset shapes (no layer data). Errors as read_field for
/// missing/non-HDF5/truncated files and wrong schema or version.
Result<FileSizes> file_sizes(const std::string& path);

/// Builds the runtime grid from the "value" layer (and "gradient" when present), with the
/// axes' min/max/count. Errors: value layer with components != 1, gradient with components
/// != D, and whatever runtime::AnyGrid::create refuses (its message, unprefixed).
Result<runtime::AnyGrid> to_runtime_grid(const FieldFile& field);

/// Stops HDF5 from running its own shutdown (H5close) when the process exits. For a program
/// that reads files it did not write, called first thing in main(), before any HDF5 use
/// (returns false when it comes too late). HDF5 1.10 loses part of a damaged object header it
/// failed to load, and its shutdown then loops over the lost memory and prints "HDF5:
/// infinite loop closing library" and a line of interface names after csef's one-line error.
/// csef closes every identifier it opens, so the shutdown has nothing left to flush; the
/// operating system reclaims the rest. Not for a library: it changes the whole process.
bool skip_hdf5_shutdown_at_exit() noexcept;

}  // namespace csef::formats
