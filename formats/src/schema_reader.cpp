// The schema reader trusts nothing in the file: every size is checked against the axes
// before memory is allocated or data is read, so a damaged or hand-edited file produces a
// one-line error instead of a crash, a huge allocation or a silently wrong grid.
#include "schema_reader.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <exception>
#include <limits>
#include <new>
#include <sstream>

#include "attributes.hpp"
#include "csef/formats/checksum.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/formats/schema.hpp"
#include "hdf5_error.hpp"
#include "hdf5_handle.hpp"
#include "open_file.hpp"

namespace csef::formats::detail {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

Result<std::string> root_string(hid_t file, const char* name) {
  auto s = read_string_attribute(file, name);
  if (!s) return make_error("root " + s.error());
  return s;
}

// Opens `name` if it is a dataset in the root group.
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

Result<AxisInfo> read_axis(hid_t file, const std::string& name) {
  const std::string what = "axis '" + name + "'";
  auto ds = open_dataset(file, name, what + ": coordinate dataset");
  if (!ds) return make_error(ds.error());
  auto dims = extent(ds->get(), what);
  if (!dims) return make_error(dims.error());
  if (dims->size() != 1) {
    return make_error(what + ": coordinate dataset has rank " + std::to_string(dims->size()) +
                      ", expected 1");
  }
  const hsize_t n = dims->front();
  if (n < 2 || n > static_cast<hsize_t>(INT_MAX)) {
    return make_error(what + " has " + std::to_string(n) + " coordinates; need 2 to " +
                      std::to_string(INT_MAX));
  }
  if (auto r = require_float(ds->get(), what + ": coordinate dataset"); !r) {
    return make_error(r.error());
  }
  if (auto r = check_storage(ds->get(), n * sizeof(double), what); !r) return make_error(r.error());
  std::vector<double> c(n);
  if (H5Dread(ds->get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.data()) < 0) {
    return hdf5_error(what + ": cannot read the coordinates");
  }
  for (hsize_t i = 0; i < n; ++i) {
    if (!std::isfinite(c[i])) {
      return make_error(what + ": coordinate " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(c[i] > c[i - 1])) {
      return make_error(what + ": coordinates are not strictly increasing (node " +
                        std::to_string(i) + " is " + fmt(c[i]) + ", node " + std::to_string(i - 1) +
                        " is " + fmt(c[i - 1]) + ")");
    }
  }
  // A regular grid is all the runtime can sample, so an unevenly spaced coordinate variable
  // (e.g. edited by another tool) must not be taken for min/max/count. The tolerance admits
  // the rounding of min + h*i but not a genuinely moved node.
  const double h = (c[n - 1] - c[0]) / static_cast<double>(n - 1);
  const double tol = 1e-6 * h + 8 * std::numeric_limits<double>::epsilon() *
                                    std::max(std::fabs(c[0]), std::fabs(c[n - 1]));
  for (hsize_t i = 1; i + 1 < n; ++i) {
    const double expected = c[0] + h * static_cast<double>(i);
    if (std::fabs(c[i] - expected) > tol) {
      return make_error(what + ": coordinates are not evenly spaced (node " + std::to_string(i) +
                        " is " + fmt(c[i]) + ", expected " + fmt(expected) + ")");
    }
  }
  AxisInfo a;
  a.name = name;
  a.axis = runtime::Axis{c[0], c[n - 1], static_cast<int>(n)};
  if (auto r = read_cf_text(ds->get(), what, a.units, a.long_name); !r) {
    return make_error(r.error());
  }
  return a;
}

std::string axes_phrase(std::size_t d) { return std::to_string(d) + (d == 1 ? " axis" : " axes"); }

// `fixed_components`: 1 for "value", D for "gradient", 0 for extra layers (any count).
Result<Layer> read_layer(hid_t file, const std::string& name, const std::vector<AxisInfo>& axes,
                         int fixed_components) {
  const std::string what = "layer '" + name + "'";
  auto ds = open_dataset(file, name, what + " (listed in csef_layers)");
  if (!ds) return make_error(ds.error());
  auto dims = extent(ds->get(), what);
  if (!dims) return make_error(dims.error());
  const std::size_t d = axes.size();
  const std::string rank = what + " has rank " + std::to_string(dims->size()) + "; with " +
                           axes_phrase(d) + " it must be ";
  if (fixed_components == 1 && dims->size() != d) {
    return make_error(rank + std::to_string(d));
  }
  if (fixed_components > 1 && dims->size() != d + 1) {
    return make_error(rank + std::to_string(d + 1) + " (one component per axis)");
  }
  if (dims->size() != d && dims->size() != d + 1) {
    return make_error(rank + std::to_string(d) + " (scalar) or " + std::to_string(d + 1) +
                      " (with components)");
  }
  std::size_t count = 1;
  for (std::size_t k = 0; k < d; ++k) {
    const auto expected = static_cast<hsize_t>(axes[k].axis.count);
    if (dims.value()[k] != expected) {
      return make_error(what + " has extent " + std::to_string(dims.value()[k]) +
                        " along dimension " + std::to_string(k) + " but axis '" + axes[k].name +
                        "' has " + std::to_string(expected) + " coordinates");
    }
    count *= static_cast<std::size_t>(expected);  // fits: the axes passed the node limit
  }
  Layer l;
  l.name = name;
  if (dims->size() == d + 1) {
    const hsize_t c = dims->back();
    if (c < 1 || c > static_cast<hsize_t>(INT_MAX) ||
        count > std::numeric_limits<std::size_t>::max() / sizeof(float) / c) {
      return make_error(what + " has an invalid components extent " + std::to_string(c));
    }
    l.components = static_cast<int>(c);
    count *= static_cast<std::size_t>(c);
  }
  if (auto r = require_float(ds->get(), what); !r) return make_error(r.error());
  if (count > std::numeric_limits<std::size_t>::max() / sizeof(float)) {
    return make_error(what + " is too large");
  }
  if (auto r = check_storage(ds->get(), count * sizeof(float), what); !r) {
    return make_error(r.error());
  }
  l.data.resize(count);
  if (H5Dread(ds->get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, l.data.data()) < 0) {
    return hdf5_error(what + ": cannot read the data (damaged file?)");
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(l.data[i])) {
      return make_error(what + " has a non-finite value (" + fmt(l.data[i]) + ") at index " +
                        std::to_string(i));
    }
  }
  auto stored = read_string_attribute(ds->get(), schema::kChecksumAttr);
  if (!stored) return make_error(what + ": " + stored.error());
  if (stored->rfind("fnv1a64:", 0) != 0 || stored->size() != 8 + 16) {
    return make_error(what + ": unsupported checksum '" + stored.value() +
                      "' (expected fnv1a64:<16 hex digits>)");
  }
  const std::string computed = layer_checksum(l.data);
  std::string stored_lower = stored.value();
  std::transform(stored_lower.begin(), stored_lower.end(), stored_lower.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (stored_lower != computed) {
    return make_error(what + ": checksum mismatch (stored " + stored.value() + ", data gives " +
                      computed + "): the data was modified or damaged after writing");
  }
  if (auto r = read_cf_text(ds->get(), what, l.units, l.long_name); !r) {
    return make_error(r.error());
  }
  return l;
}

Result<std::vector<Attribute>> read_user_attributes(hid_t file) {
  auto names = attribute_names(file);
  if (!names) return make_error("root: " + names.error());
  std::vector<Attribute> out;
  for (const std::string& name : names.value()) {
    if (schema::is_reserved_attribute(name)) continue;  // consumed by the reader
    auto v = read_attribute(file, name);
    if (!v) return make_error("root " + v.error());
    out.push_back({name, std::move(v.value())});
  }
  return out;
}

}  // namespace

Result<SchemaHeader> read_schema_header(hid_t file) {
  SchemaHeader h;
  if (!has_attribute(file, schema::kSchemaAttr)) {
    return make_error(std::string("root attribute '") + schema::kSchemaAttr +
                      "' is missing: not a csef field file");
  }
  auto name = root_string(file, schema::kSchemaAttr);
  if (!name) return make_error(name.error());
  if (name.value() != kSchemaName) {
    return make_error(std::string(schema::kSchemaAttr) + " is '" + name.value() + "', expected '" +
                      kSchemaName + "': not a csef field file");
  }
  auto version = read_int_attribute(file, schema::kVersionAttr);
  if (!version) return make_error("root " + version.error());
  if (version.value() != kSchemaVersion) {
    return make_error("unsupported " + std::string(schema::kVersionAttr) + " " +
                      std::to_string(version.value()) + " (this build reads version " +
                      std::to_string(kSchemaVersion) + ")");
  }
  h.version = version.value();
  auto kind = root_string(file, schema::kKindAttr);
  if (!kind) return make_error(kind.error());
  h.kind = std::move(kind.value());

  auto axes = read_string_array_attribute(file, schema::kAxesAttr);
  if (!axes) return make_error("root " + axes.error());
  if (axes->empty() || axes->size() > static_cast<std::size_t>(kMaxAxes)) {
    return make_error("file has " + std::to_string(axes->size()) + " axes (" + schema::kAxesAttr +
                      "); csef fields have 1 to " + std::to_string(kMaxAxes));
  }
  auto layers = read_string_array_attribute(file, schema::kLayersAttr);
  if (!layers) return make_error("root " + layers.error());
  // Names become HDF5 paths: reject anything that could point outside the root group.
  for (const auto* list : {&axes.value(), &layers.value()}) {
    for (const std::string& n : *list) {
      if (!is_valid_dataset_name(n)) return make_error("invalid dataset name '" + n + "' listed");
    }
  }
  for (std::size_t i = 0; i < layers->size(); ++i) {
    if (std::find(layers->begin(), layers->begin() + static_cast<std::ptrdiff_t>(i),
                  (*layers)[i]) != layers->begin() + static_cast<std::ptrdiff_t>(i)) {
      return make_error("layer '" + (*layers)[i] + "' is listed twice in " + schema::kLayersAttr);
    }
  }
  if (std::find(layers->begin(), layers->end(), schema::kValueLayer) == layers->end()) {
    return make_error(std::string("required layer 'value' is missing (not listed in ") +
                      schema::kLayersAttr + ")");
  }
  h.axis_names = std::move(axes.value());
  h.layer_names = std::move(layers.value());
  return h;
}

Result<FieldFile> read_schema(hid_t file) {
  auto header = read_schema_header(file);
  if (!header) return make_error(header.error());
  FieldFile field;
  field.kind = header->kind;
  for (const std::string& name : header->axis_names) {
    auto a = read_axis(file, name);
    if (!a) return make_error(a.error());
    field.axes.push_back(std::move(a.value()));
  }
  if (field.node_count() == std::numeric_limits<std::size_t>::max()) {
    return make_error("grid has too many nodes");
  }
  for (const std::string& name : header->layer_names) {
    const int fixed = name == schema::kValueLayer      ? 1
                      : name == schema::kGradientLayer ? static_cast<int>(field.axes.size())
                                                       : 0;
    auto l = read_layer(file, name, field.axes, fixed);
    if (!l) return make_error(l.error());
    if (name == schema::kValueLayer) {
      field.value = std::move(l.value());
    } else if (name == schema::kGradientLayer) {
      field.gradient = std::move(l.value());
    } else {
      field.extra_layers.push_back(std::move(l.value()));
    }
  }
  auto attrs = read_user_attributes(file);
  if (!attrs) return make_error(attrs.error());
  field.attributes = std::move(attrs.value());
  // The same rules as write_field, so a file edited by other tools cannot smuggle in a
  // field write_field would have refused (duplicate layers, wrong gradient width, ...).
  if (auto r = validate_field(field); !r) return make_error(r.error());
  return field;
}

}  // namespace csef::formats::detail

namespace csef::formats {

Result<FieldFile> read_field(const std::string& path) {
  try {
    detail::ErrorSilencer silence;
    auto file = detail::open_for_read(path);
    if (!file) return make_error(file.error());
    auto field = detail::read_schema(file->get());
    if (!field) return make_error(path + ": " + field.error());
    return field;
  } catch (const std::bad_alloc&) {
    return make_error(path + ": out of memory while reading");
  } catch (const std::exception& e) {
    return make_error(path + ": " + e.what());
  } catch (...) {
    return make_error(path + ": unexpected error while reading");
  }
}

}  // namespace csef::formats
