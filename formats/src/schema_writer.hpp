// Writing one FieldFile as the csef HDF5 schema (docs/formats.md) into a new file.
#pragma once

#include <string>

#include "csef/formats/hdf5_io.hpp"

namespace csef::formats::detail {

/// Creates `file` (which must not exist) and writes `field`, which must have passed
/// validate_field. Flushes and closes the file before returning. Errors are one line without
/// the path; the caller removes the file on failure. Call with an ErrorSilencer alive.
Result<void> write_schema_file(const std::string& file, const FieldFile& field,
                               const WriteOptions& options);

}  // namespace csef::formats::detail
