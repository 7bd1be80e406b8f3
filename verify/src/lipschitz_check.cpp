#include "csef/verify/lipschitz_check.hpp"

#include <algorithm>
#include <cmath>

#include "csef/baker/grid_spec.hpp"
#include "csef/baker/parallel_nodes.hpp"
#include "csef/baker/progress.hpp"

namespace csef::verify {

namespace {

// One neighbour offset: its index steps per axis, node-index step and weighted length.
struct Offset {
  std::vector<int> step;
  std::int64_t delta = 0;
  double length = 0.0;
};

// Offsets in {-reach..reach}^D whose first non-zero step is positive: each unordered pair once.
std::vector<Offset> half_offsets(const std::vector<runtime::Axis>& axes,
                                 const std::vector<double>& weights,
                                 const std::vector<std::int64_t>& stride, int reach) {
  const int d = static_cast<int>(axes.size());
  std::vector<Offset> out;
  std::vector<int> s(static_cast<std::size_t>(d), -reach);
  for (;;) {
    int first = 0;
    for (int i = 0; i < d && first == 0; ++i) first = s[i];
    if (first > 0) {
      Offset o;
      o.step = s;
      double l2 = 0.0;
      for (int i = 0; i < d; ++i) {
        o.delta += s[i] * stride[i];
        l2 += std::pow(weights[i] * axes[i].spacing() * s[i], 2);
      }
      o.length = std::sqrt(l2);
      out.push_back(o);
    }
    int i = d - 1;
    while (i >= 0 && s[i] == reach) s[i--] = -reach;
    if (i < 0) break;
    ++s[i];
  }
  return out;
}

}  // namespace

LipschitzReport check_lipschitz(const std::vector<runtime::Axis>& axes,
                                const std::vector<float>& values,
                                const std::vector<double>& weights, int reach, bool signed_field,
                                int threads, double value_error) {
  const int d = static_cast<int>(axes.size());
  baker::GridSpec grid{axes};
  std::vector<std::int64_t> stride(static_cast<std::size_t>(d), 1);
  for (int k = d - 2; k >= 0; --k) stride[k] = stride[k + 1] * axes[k + 1].count;
  const std::vector<Offset> offsets = half_offsets(axes, weights, stride, reach);
  const double cross = std::sqrt(2.0);

  // One report per row (parallel_rows writes each row once), merged in row order so that
  // the worst pair does not depend on the thread count.
  const auto row_length = static_cast<std::uint64_t>(axes[d - 1].count);
  const std::uint64_t rows = grid.node_count() / row_length;
  std::vector<LipschitzReport> per_row(rows);
  baker::Progress quiet("", grid.node_count(), false);
  baker::parallel_rows(grid, threads, quiet, [&](std::uint64_t first, std::uint64_t count) {
    LipschitzReport& r = per_row[first / row_length];
    r.max_excess = -INFINITY;
    std::vector<int> ix(static_cast<std::size_t>(d));
    for (std::uint64_t x = first; x < first + count; ++x) {
      std::uint64_t rest = x;
      for (int i = d - 1; i >= 0; --i) {
        ix[i] = static_cast<int>(rest % static_cast<std::uint64_t>(axes[i].count));
        rest /= static_cast<std::uint64_t>(axes[i].count);
      }
      const double fx = values[x];
      // Nodes at least `reach` from every border (most of them) need no bounds test.
      bool interior = true;
      for (int i = 0; i < d && interior; ++i)
        interior = ix[i] >= reach && ix[i] + reach < axes[i].count;
      for (const Offset& o : offsets) {
        bool in = true;
        for (int i = 0; i < d && in && !interior; ++i) {
          const int j = ix[i] + o.step[i];
          in = j >= 0 && j < axes[i].count;
        }
        if (!in) continue;
        const auto y = static_cast<std::uint64_t>(static_cast<std::int64_t>(x) + o.delta);
        const double fy = values[y];
        const bool across = signed_field && ((fx < 0 && fy > 0) || (fx > 0 && fy < 0));
        const double excess = std::abs(fx - fy) - (across ? cross : 1.0) * o.length;
        ++r.pairs;
        if (!(excess <= 6e-8 * (std::abs(fx) + std::abs(fy)) + 2.0 * value_error)) ++r.violations;
        if (excess > r.max_excess || !std::isfinite(excess)) {
          r.max_excess = std::isfinite(excess) ? excess : INFINITY;
          r.worst_a = x;
          r.worst_b = y;
          r.worst_distance = o.length;
        }
      }
    }
  });
  LipschitzReport out;
  out.max_excess = -INFINITY;
  for (const LipschitzReport& r : per_row) {
    out.pairs += r.pairs;
    out.violations += r.violations;
    if (r.pairs > 0 && r.max_excess > out.max_excess) {
      out.max_excess = r.max_excess;
      out.worst_a = r.worst_a;
      out.worst_b = r.worst_b;
      out.worst_distance = r.worst_distance;
    }
  }
  if (out.pairs == 0) out.max_excess = 0.0;
  return out;
}

}  // namespace csef::verify
