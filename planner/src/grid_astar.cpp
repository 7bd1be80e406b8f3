#include "csef/planner/grid_astar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace csef::planner {

namespace {

// Voxel coordinates of index i (row-major, axis 0 slowest).
std::array<int, 3> coords(const TsefGraph& g, std::size_t i) noexcept {
  std::array<int, 3> c{0, 0, 0};
  for (int d = g.dim() - 1; d >= 0; --d) {
    const auto n = static_cast<std::size_t>(g.axes[d].count);
    c[d] = static_cast<int>(i % n);
    i /= n;
  }
  return c;
}

double distance(const TsefGraph& g, std::size_t u, std::size_t v) noexcept {
  const std::array<int, 3> a = coords(g, u), b = coords(g, v);
  double s = 0.0;
  for (int d = 0; d < g.dim(); ++d) {
    const double x = (a[d] - b[d]) * g.axes[d].spacing();
    s += x * x;
  }
  return std::sqrt(s);
}

}  // namespace

double edge_cost(const TsefGraph& g, std::size_t u, std::size_t v, double lambda) noexcept {
  return distance(g, u, v) + lambda * std::max(static_cast<double>(g.value[v]), 0.0);
}

AstarResult AstarSearch::run(const TsefGraph& g, std::size_t start, std::size_t goal,
                             const AstarOptions& o) {
  AstarResult r;
  const std::size_t n = g.voxel_count();
  if (start >= n || goal >= n || !(o.lambda >= 0.0) || !std::isfinite(o.lambda) ||
      g.value.size() != n || g.reachable.size() != n)
    return r;
  r.status = AstarStatus::NoPath;
  if (!g.reachable[start] || !g.reachable[goal]) return r;

  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (g_.size() != n) {
    g_.assign(n, kInf);
    parent_.assign(n, n);
    closed_.assign(n, 0);
    touched_.clear();
  }
  // Reset only what the previous search touched.
  for (const std::size_t i : touched_) g_[i] = kInf, parent_[i] = n, closed_[i] = 0;
  touched_.clear();

  const fields::TaskVector goal_p = g.point(goal);
  auto h = [&](std::size_t i) { return (g.point(i) - goal_p).norm(); };
  using Entry = std::pair<double, std::size_t>;  // (g + h, voxel)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g_[start] = 0.0;
  touched_.push_back(start);
  open.emplace(h(start), start);

  const int dim = g.dim();
  std::array<int, 3> count{1, 1, 1};
  std::array<std::size_t, 3> stride{0, 0, 0};
  for (int d = 0; d < dim; ++d) count[d] = g.axes[d].count;
  for (int d = dim - 1; d >= 0; --d)
    stride[d] = d == dim - 1 ? 1 : stride[d + 1] * static_cast<std::size_t>(count[d + 1]);

  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed_[u]) continue;  // a stale duplicate of a voxel already expanded
    closed_[u] = 1;
    if (u == goal) break;
    if (r.expansions >= o.max_expansions) {
      r.status = AstarStatus::MaxExpansions;
      return r;
    }
    ++r.expansions;
    const std::array<int, 3> c = coords(g, u);
    // Every offset in {-1, 0, 1}^dim except 0.
    for (int dz = dim > 2 ? -1 : 0; dz <= (dim > 2 ? 1 : 0); ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::array<int, 3> off{dx, dy, dz};
          if (dx == 0 && dy == 0 && dz == 0) continue;
          std::size_t v = 0;
          bool inside = true;
          for (int d = 0; d < dim; ++d) {
            const int k = c[d] + off[d];
            inside = inside && k >= 0 && k < count[d];
            v += static_cast<std::size_t>(std::max(k, 0)) * stride[d];
          }
          if (!inside || !g.reachable[v] || closed_[v]) continue;
          const double gv = g_[u] + edge_cost(g, u, v, o.lambda);
          if (gv < g_[v]) {
            if (g_[v] == kInf) touched_.push_back(v);
            g_[v] = gv;
            parent_[v] = u;
            open.emplace(gv + h(v), v);
          }
        }
  }
  if (!closed_[goal]) return r;  // NoPath: the open list emptied first
  r.status = AstarStatus::Found;
  r.cost = g_[goal];
  for (std::size_t v = goal; v != n; v = parent_[v]) r.path.push_back(v);
  std::reverse(r.path.begin(), r.path.end());
  return r;
}

}  // namespace csef::planner
