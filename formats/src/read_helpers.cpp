// Defensive dataset access for the schema reader.
#include "read_helpers.hpp"

#include <sstream>

#include "attributes.hpp"
#include "csef/formats/schema.hpp"
#include "hdf5_error.hpp"

namespace csef::formats::detail {

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

Result<DatasetHandle> open_dataset(hid_t file, const std::string& name, const std::string& what) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) {
    hdf5_error_detail();  // discard
    return make_error(what + " is missing");
  }
  DatasetHandle ds(H5Dopen2(file, name.c_str(), H5P_DEFAULT));
  if (!ds) return hdf5_error(what + " cannot be opened as a dataset");
  return ds;
}

// Deflate expands at most ~1032:1, so a dataset whose declared size exceeds its stored bytes
// by far more is damaged or crafted (e.g. unwritten chunks behind a huge extent). Refusing it
// here keeps a tiny file from making the reader allocate gigabytes.
Result<void> check_storage(hid_t ds, std::uint64_t raw_bytes, const std::string& what) {
  constexpr std::uint64_t kMaxRatio = 2048;
  constexpr std::uint64_t kSlack = 64 * 1024;
  const std::uint64_t stored = H5Dget_storage_size(ds);
  if (raw_bytes > kSlack && raw_bytes / kMaxRatio > stored) {
    return make_error(what + " declares " + std::to_string(raw_bytes) + " bytes but stores only " +
                      std::to_string(stored) + ": the file is damaged");
  }
  return {};
}

Result<std::vector<hsize_t>> extent(hid_t ds, const std::string& what) {
  DataspaceHandle space(H5Dget_space(ds));
  if (!space) return hdf5_error(what + ": cannot read the shape");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) return hdf5_error(what + ": cannot read the shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) {
    return hdf5_error(what + ": cannot read the shape");
  }
  return dims;
}

Result<void> require_float(hid_t ds, const std::string& what) {
  DatatypeHandle t(H5Dget_type(ds));
  if (!t) return hdf5_error(what + ": cannot read the datatype");
  if (H5Tget_class(t.get()) != H5T_FLOAT) return make_error(what + " is not floating-point data");
  return {};
}

Result<void> read_cf_text(hid_t obj, const std::string& what, std::string& units,
                          std::string& long_name) {
  auto u = read_string_attribute(obj, schema::kUnitsAttr);
  if (!u) return make_error(what + ": " + u.error());
  auto l = read_string_attribute(obj, schema::kLongNameAttr);
  if (!l) return make_error(what + ": " + l.error());
  units = std::move(u.value());
  long_name = std::move(l.value());
  return {};
}

}  // namespace csef::formats::detail
