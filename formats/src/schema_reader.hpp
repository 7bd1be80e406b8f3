// Reading the csef HDF5 schema (docs/formats.md) from an open file.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::formats::detail {

/// The root attributes that say what the file is and where its parts are.
struct SchemaHeader {
  std::int64_t version = 0;
  std::string kind;
  std::vector<std::string> axis_names;   ///< csef_axes, 1..7 valid names
  std::vector<std::string> layer_names;  ///< csef_layers, valid names, includes "value"
};

/// Checks csef_schema and csef_schema_version and reads kind, csef_axes and csef_layers.
/// Errors are one line without the path.
Result<SchemaHeader> read_schema_header(hid_t file);

/// Reads and validates the whole field. Errors are one line without the path.
Result<FieldFile> read_schema(hid_t file);

}  // namespace csef::formats::detail
