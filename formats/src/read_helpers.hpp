// Shared pieces of the schema reader: opening and sizing datasets defensively.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"
#include "hdf5_handle.hpp"

namespace csef::formats::detail {

/// `v` with 17 significant digits (enough to tell any two doubles apart in a message).
std::string fmt(double v);

/// Opens `name` if it is a dataset in the root group; "<what> is missing" otherwise.
Result<DatasetHandle> open_dataset(hid_t file, const std::string& name, const std::string& what);

/// The dataset's extent, one entry per dimension.
Result<std::vector<hsize_t>> extent(hid_t ds, const std::string& what);

/// Fails unless the dataset holds floating-point data (any width; read converts).
Result<void> require_float(hid_t ds, const std::string& what);

/// Fails when `raw_bytes` is implausibly large for the bytes actually stored.
Result<void> check_storage(hid_t ds, std::uint64_t raw_bytes, const std::string& what);

/// Reads the required CF attributes `units` and `long_name`.
Result<void> read_cf_text(hid_t obj, const std::string& what, std::string& units,
                          std::string& long_name);

/// Reads and checks one coordinate dataset (1-D, >= 2 finite, strictly increasing, evenly
/// spaced values) and its CF attributes.
Result<AxisInfo> read_axis(hid_t file, const std::string& name);

/// Reads one layer and checks it against the axes: rank, extents, float data, finite values,
/// checksum, CF attributes. `fixed_components`: 1 for "value", D for "gradient", 0 (any) for
/// extra layers.
Result<Layer> read_layer(hid_t file, const std::string& name, const std::vector<AxisInfo>& axes,
                         int fixed_components);

}  // namespace csef::formats::detail
