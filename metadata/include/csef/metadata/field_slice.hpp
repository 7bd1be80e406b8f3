// A 2-D slice of a baked field through a point (`csef slice`, and any program that draws one):
// an n x n raster over two of the field's axes, the other coordinates held at the point,
// looked up with the runtime (what a planner sees, not the analytic field) and streamed as CSV.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/any_grid.hpp"
#include "csef/runtime/result.hpp"

namespace csef::metadata {

struct SliceRequest {
  int ax = 0, ay = 1;      ///< the slice's axes (0-based, different)
  int pixels = 400;        ///< raster width and height
  std::vector<double> at;  ///< the point it passes through (the axes' units), one per axis
};

struct SliceRange {
  double lo = 0.0, hi = 0.0;  ///< the value range of the pixels at or below `cut`
  /// Task-space fields hold a penalty where unreachable: a value above `cut` (just above the
  /// largest reachable value) is (interpolated with) the penalty. Infinity for a field without
  /// a reachable layer.
  double cut = 0.0;
};

/// The point a slice passes through by default: the file's q_opt where it has one of the
/// field's dimension, else the grid's centre.
std::vector<double> default_slice_point(const formats::FieldFile& file);

/// Checks `r` against the file: two different axes in range, one coordinate per axis, each
/// finite. Errors name what is wrong.
Result<void> check_slice(const formats::FieldFile& file, const SliceRequest& r);

/// The coordinates the slice holds fixed, as text: "q1 = 0.42 rad, q4 = 0.12 rad" (empty for
/// a 2-D field).
std::string fixed_coordinates(const formats::FieldFile& file, const SliceRequest& r);

/// Writes the slice to `csv`: a header "<x>,<y>,value,g_<x>,g_<y>,status" followed by the
/// fixed coordinates' axis names (constant columns, so the file says where it was cut), and
/// pixels^2 rows, image rows top-down; `grid` is `file` as a runtime grid. Returns the value
/// range; check_slice(file, r) must hold.
SliceRange write_slice_csv(const formats::FieldFile& file, const runtime::AnyGrid& grid,
                           const SliceRequest& r, std::ostream& csv);

}  // namespace csef::metadata
