// Reading one layer. Every size is checked against the axes before memory is allocated or
// data is read, and the data must be finite and match its checksum.
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <limits>

#include "attributes.hpp"
#include "csef/formats/checksum.hpp"
#include "csef/formats/schema.hpp"
#include "hdf5_error.hpp"
#include "read_helpers.hpp"

namespace csef::formats::detail {
namespace {

std::string axes_phrase(std::size_t d) { return std::to_string(d) + (d == 1 ? " axis" : " axes"); }

}  // namespace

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

}  // namespace csef::formats::detail
