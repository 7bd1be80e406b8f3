#include "csef/config/point_columns.hpp"

#include <algorithm>
#include <cctype>

#include "csef/config/parse.hpp"

namespace csef::config {

Result<std::optional<std::vector<std::size_t>>> header_columns(
    std::string_view line, const std::vector<std::string>& axes) {
  if (parse_coordinate_list(line)) return std::optional<std::vector<std::size_t>>();
  std::vector<std::string> names;
  std::string_view rest = line;
  while (true) {
    const std::size_t comma = rest.find(',');
    names.emplace_back(trim(rest.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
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

}  // namespace csef::config
