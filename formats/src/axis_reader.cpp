// Reading a coordinate dataset back into an AxisInfo. The runtime can only sample regular
// grids, so the coordinates must really be min + i*h; anything else is refused rather than
// silently approximated by min/max/count.
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

#include "hdf5_error.hpp"
#include "read_helpers.hpp"

namespace csef::formats::detail {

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

}  // namespace csef::formats::detail
