// Point files with a header (`csef query --points`): the tool's own CSVs (plan paths, slices,
// trial series) start with a line of column names; the columns named after the field's axes
// are its coordinates, whatever else the file holds and in whatever order.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::config {

/// For the first line of a point file: nullopt when it is not a header (a line of numbers,
/// or one whose cells do not all start like names: a bad point line); else, per axis in `axes`' order, the index of the column of that name. Errors: a header
/// that names no column for some axis ("header names no column 'q3' (columns: t, q1, q2)"),
/// or names one twice.
Result<std::optional<std::vector<std::size_t>>> header_columns(
    std::string_view line, const std::vector<std::string>& axes);

/// The coordinates of a row of a file with a header: the cells at `columns` (header_columns'
/// answer), in its order; the other cells (a status, a name) are not read. Errors: a row with
/// fewer cells, or a cell that is not a number ("column 2: 'ok' is not a number").
Result<std::vector<double>> pick_columns(std::string_view line,
                                         const std::vector<std::size_t>& columns);

}  // namespace csef::config
