#include "csef/metadata/field_slice.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/attributes.hpp"

namespace csef::metadata {

namespace {

// Just above the largest reachable value; infinity without a reachable layer.
double unreachable_cut(const formats::FieldFile& file) {
  const formats::Layer* reach = file.find_layer(kLayerReachable);
  if (!reach) return INFINITY;
  double top = 0.0;
  for (std::size_t i = 0; i < reach->data.size(); ++i)
    if (reach->data[i] != 0.0f) top = std::max(top, static_cast<double>(file.value.data[i]));
  return top * (1.0 + 1e-6);
}

}  // namespace

std::vector<double> default_slice_point(const formats::FieldFile& file) {
  const std::size_t d = file.axes.size();
  if (Result<std::vector<double>> q = numbers_attribute(file, kQOpt); q && q->size() == d)
    return *q;
  std::vector<double> at(d);
  for (std::size_t i = 0; i < d; ++i) at[i] = 0.5 * (file.axes[i].axis.min + file.axes[i].axis.max);
  return at;
}

Result<void> check_slice(const formats::FieldFile& file, const SliceRequest& r) {
  const int d = static_cast<int>(file.axes.size());
  if (d < 2) return make_error("a 1-D field has no 2-D slice");
  if (r.ax < 0 || r.ax >= d || r.ay < 0 || r.ay >= d || r.ax == r.ay)
    return make_error("need two different axes in 1.." + std::to_string(d));
  if (static_cast<int>(r.at.size()) != d)
    return make_error("the slice point needs " + std::to_string(d) + " numbers");
  for (double v : r.at)
    if (!std::isfinite(v)) return make_error("the slice point has a non-finite coordinate");
  if (r.pixels < 1) return make_error("the raster needs at least one pixel");
  return {};
}

std::string fixed_coordinates(const formats::FieldFile& file, const SliceRequest& r) {
  std::ostringstream s;
  for (std::size_t i = 0; i < file.axes.size() && i < r.at.size(); ++i) {
    if (static_cast<int>(i) == r.ax || static_cast<int>(i) == r.ay) continue;
    s << (s.tellp() > 0 ? ", " : "") << file.axes[i].name << " = " << r.at[i] << " "
      << file.axes[i].units;
  }
  return s.str();
}

SliceRange write_slice_csv(const formats::FieldFile& file, const runtime::AnyGrid& grid,
                           const SliceRequest& r, std::ostream& csv) {
  const std::string& x = file.axes[r.ax].name;
  const std::string& y = file.axes[r.ay].name;
  csv << x << "," << y << ",value,g_" << x << ",g_" << y << ",status";
  std::ostringstream fixed;  // the constant columns, one value per fixed axis
  fixed.precision(csv.precision());
  for (std::size_t i = 0; i < file.axes.size(); ++i)
    if (static_cast<int>(i) != r.ax && static_cast<int>(i) != r.ay) {
      csv << "," << file.axes[i].name;
      fixed << "," << r.at[i];
    }
  csv << "\n";
  SliceRange range{INFINITY, -INFINITY, unreachable_cut(file)};
  const runtime::Axis& X = grid.axes()[r.ax];
  const runtime::Axis& Y = grid.axes()[r.ay];
  std::vector<double> q = r.at, g(q.size());
  const int n = r.pixels;
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      q[r.ax] = X.min + (X.max - X.min) * (col + 0.5) / n;
      q[r.ay] = Y.max - (Y.max - Y.min) * (row + 0.5) / n;  // image rows run top-down
      double v = 0;
      const runtime::Status s = grid.sample(q.data(), &v, g.data());
      if (v <= range.cut) {
        range.lo = std::min(range.lo, v);
        range.hi = std::max(range.hi, v);
      }
      csv << q[r.ax] << "," << q[r.ay] << "," << v << "," << g[r.ax] << "," << g[r.ay] << ","
          << runtime::to_string(s) << fixed.str() << "\n";
    }
  }
  return range;
}

}  // namespace csef::metadata
