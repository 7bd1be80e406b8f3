#include "csef/baker/grid_spec.hpp"

#include <cstdio>

#include <cmath>
#include <limits>
#include <string>

namespace csef::baker {

std::uint64_t GridSpec::node_count() const noexcept {
  if (axes.empty()) return 0;
  std::uint64_t n = 1;
  for (const auto& a : axes) {
    const auto c = static_cast<std::uint64_t>(a.count > 0 ? a.count : 0);
    if (c != 0 && n > std::numeric_limits<std::uint64_t>::max() / c)
      return std::numeric_limits<std::uint64_t>::max();
    n *= c;
  }
  return n;
}

void GridSpec::node(std::uint64_t index, double* q) const noexcept {
  for (int i = dim() - 1; i >= 0; --i) {
    const auto c = static_cast<std::uint64_t>(axes[i].count);
    q[i] = axes[i].node(static_cast<int>(index % c));
    index /= c;
  }
}

std::vector<double> GridSpec::spacing() const {
  std::vector<double> h;
  for (const auto& a : axes) h.push_back(a.spacing());
  return h;
}

Result<GridSpec> make_grid(const fields::JointVector& lower, const fields::JointVector& upper,
                           const std::vector<int>& counts) {
  const auto n = static_cast<std::size_t>(counts.size());
  if (n < 1 || n > 7) return make_error("grid: " + std::to_string(n) + " axes, need 1 to 7");
  if (static_cast<std::size_t>(lower.size()) != n || static_cast<std::size_t>(upper.size()) != n)
    return make_error("grid: " + std::to_string(n) + " point counts but " +
                      std::to_string(lower.size()) + " joints");
  GridSpec spec;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string axis = "grid axis " + std::to_string(i + 1) + ": ";
    if (counts[i] < 2)
      return make_error(axis + "point count " + std::to_string(counts[i]) + " < 2");
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || !(lower[i] < upper[i]))
      return make_error(axis + "needs finite lower < upper");
    spec.axes.push_back(runtime::Axis{lower[i], upper[i], counts[i]});
  }
  return spec;
}

std::uint64_t estimate_bytes(const GridSpec& spec, int floats_per_node) noexcept {
  const std::uint64_t nodes = spec.node_count();
  const auto per = static_cast<std::uint64_t>(floats_per_node) * sizeof(float);
  if (per != 0 && nodes > std::numeric_limits<std::uint64_t>::max() / per)
    return std::numeric_limits<std::uint64_t>::max();
  return nodes * per;
}

std::string format_bytes(std::uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 6) {
    v /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", v, units[u]);
  return buf;
}

Result<void> check_memory(std::uint64_t need, const GridSpec& grid, const char* what,
                          std::uint64_t max_memory) {
  if (need <= max_memory) return {};
  return make_error("grid: " + format_bytes(need) + " needed for " +
                    std::to_string(grid.node_count()) + " " + what + ", max_memory allows " +
                    format_bytes(max_memory));
}

}  // namespace csef::baker
