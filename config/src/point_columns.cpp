#include "csef/config/point_columns.hpp"

#include <algorithm>
#include <cctype>

#include "csef/config/parse.hpp"

namespace csef::config {

namespace {
// The comma-separated cells of a line, untrimmed.
std::vector<std::string_view> cells_of(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::string_view rest = line;;) {
    const std::size_t comma = rest.find(',');
    cells.push_back(rest.substr(0, comma));
    if (comma == std::string_view::npos) return cells;
    rest.remove_prefix(comma + 1);
  }
}
}  // namespace

Result<std::optional<std::vector<std::size_t>>> header_columns(
    std::string_view line, const std::vector<std::string>& axes) {
  if (parse_coordinate_list(line)) return std::optional<std::vector<std::size_t>>();
  std::vector<std::string> names;
  for (std::string_view cell : cells_of(line)) names.emplace_back(trim(cell));
  // A header is names, not numbers that failed to parse: "0.1,abc" stays a bad point line,
  // for the point reader to name.
  for (const std::string& n : names)
    if (n.empty() || !(std::isalpha(static_cast<unsigned char>(n[0])) || n[0] == '_'))
      return std::optional<std::vector<std::size_t>>();
  std::vector<std::size_t> index;
  for (const std::string& axis : axes) {
    const auto at = std::find(names.begin(), names.end(), axis);
    if (at == names.end()) {
      std::string listed;
      for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
      return make_error("header names no column '" + axis + "' (columns: " + listed + ")");
    }
    if (std::find(at + 1, names.end(), axis) != names.end())
      return make_error("header names column '" + axis + "' twice");
    index.push_back(static_cast<std::size_t>(at - names.begin()));
  }
  return std::optional<std::vector<std::size_t>>(index);
}

Result<std::vector<double>> pick_columns(std::string_view line,
                                         const std::vector<std::size_t>& columns) {
  const std::vector<std::string_view> cells = cells_of(line);
  std::vector<double> q;
  for (std::size_t c : columns) {
    if (c >= cells.size())
      return make_error(std::to_string(cells.size()) + " columns, fewer than the header's");
    Result<std::vector<double>> v = parse_coordinate_list(cells[c]);
    if (!v || v->size() != 1)
      return make_error("column " + std::to_string(c + 1) + ": '" + std::string(cells[c]) +
                        "' is not a number");
    q.push_back(v->front());
  }
  return q;
}

}  // namespace csef::config
