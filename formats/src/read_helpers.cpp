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
  // Only hard links: a soft or external link would make the reader open another object or
  // another file (any path on the machine) named by the file's author.
  H5L_info_t link{};
  if (H5Lget_info(file, name.c_str(), &link, H5P_DEFAULT) < 0) {
    return hdf5_error(what + " cannot be inspected");
  }
  if (link.type != H5L_TYPE_HARD) {
    return make_error(what + " is a " + (link.type == H5L_TYPE_EXTERNAL ? "external" : "soft") +
                      " link; csef files hold their datasets themselves");
  }
  DatasetHandle ds(H5Dopen2(file, name.c_str(), H5P_DEFAULT));
  if (!ds) return hdf5_error(what + " cannot be opened as a dataset");
  // External raw storage (H5Pset_external) or a virtual dataset reads its values from other
  // files: a crafted field could read /etc/passwd or block on a FIFO. csef stores values
  // inside the file only (contiguous, compact or chunked).
  PlistHandle dcpl(H5Dget_create_plist(ds.get()));
  if (!dcpl) return hdf5_error(what + ": cannot read the storage properties");
  const int external = H5Pget_external_count(dcpl.get());
  const H5D_layout_t layout = H5Pget_layout(dcpl.get());
  if (external < 0 || layout < 0) return hdf5_error(what + ": cannot read the storage properties");
  if (external > 0) return make_error(what + " stores its values in external files; refused");
  if (layout != H5D_CONTIGUOUS && layout != H5D_CHUNKED && layout != H5D_COMPACT) {
    return make_error(what + " is a virtual dataset (values from other files); refused");
  }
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
