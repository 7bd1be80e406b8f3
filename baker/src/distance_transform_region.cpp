#include "csef/baker/distance_transform_region.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "csef/baker/distance_transform_1d.hpp"
#include "csef/baker/parallel_nodes.hpp"
#include "distance_transform_passes.hpp"

namespace csef::baker {

namespace {

using detail::LineBlock;

// Is node value l inside Omega? One definition for the crossings and the sign.
inline bool inside(double l) noexcept { return l <= 0.0; }

// Where the linear interpolant from l0 (t = 0) to l1 (t = 1) crosses zero, for an edge
// whose ends are on different sides. l0 - l1 != 0 there, and t is in [0, 1].
inline double crossing(double l0, double l1) noexcept { return l0 / (l0 - l1); }

// Per-thread buffers of the crossing pass.
struct CrossingScratch {
  std::vector<double> level, out, pos, zero;
  std::vector<int> argmin;
  EnvelopeScratch envelope;
};

// The first pass of transform k: along axis k, the squared weighted distance from every
// node to the crossings on its own line (parabola vertices at sub-cell positions, offset 0;
// +inf on a line without a crossing).
void crossing_pass(const GridSpec& grid, int k, double a, const double* level, double* values,
                   int threads) {
  std::vector<CrossingScratch> scratch(static_cast<std::size_t>(resolve_threads(threads)));
  detail::for_each_line_block(grid, k, threads, [&](const LineBlock& b, int thread) {
    CrossingScratch& s = scratch[static_cast<std::size_t>(thread)];
    const auto n = static_cast<std::size_t>(b.n);
    if (s.level.size() < detail::kLanes * n) {
      s.level.resize(detail::kLanes * n);
      s.out.resize(detail::kLanes * n);
      s.pos.resize(n);
      s.zero.assign(n, 0.0);
      s.argmin.resize(n);
    }
    detail::gather(level, b, s.level.data());
    for (int j = 0; j < b.lanes; ++j) {
      const double* l = s.level.data() + static_cast<std::ptrdiff_t>(j) * b.n;
      int m = 0;
      for (int i = 0; i + 1 < b.n; ++i) {
        if (inside(l[i]) == inside(l[i + 1])) continue;
        s.pos[m++] = static_cast<double>(i) + crossing(l[i], l[i + 1]);
      }
      double* out = s.out.data() + static_cast<std::ptrdiff_t>(j) * b.n;
      envelope_1d_points(s.pos.data(), s.zero.data(), m, b.n, a, out, nullptr, s.envelope);
    }
    detail::scatter(s.out.data(), b, values);
  });
}

}  // namespace

Result<std::vector<float>> region_distance_field(const GridSpec& grid,
                                                 const std::vector<double>& level,
                                                 const fields::JointVector& weights,
                                                 bool signed_inside, int threads) {
  if (auto ok = detail::check_grid(grid); !ok) return make_error(ok.error());
  const int d = grid.dim();
  const std::uint64_t nodes = grid.node_count();
  if (level.size() != nodes)
    return make_error("region distance: " + std::to_string(level.size()) + " level values for " +
                      std::to_string(nodes) + " grid nodes");
  if (weights.size() != d)
    return make_error("region distance: " + std::to_string(weights.size()) + " weights for " +
                      std::to_string(d) + " axes");
  for (int i = 0; i < d; ++i)
    if (!std::isfinite(weights[i]) || !(weights[i] > 0))
      return make_error("region distance: weight " + std::to_string(i + 1) +
                        " must be finite and > 0");
  std::uint64_t inside_nodes = 0;
  for (std::uint64_t i = 0; i < nodes; ++i) {
    if (!std::isfinite(level[i]))
      return make_error("region distance: level of node " + std::to_string(i) + " is not finite");
    inside_nodes += inside(level[i]);
  }
  if (inside_nodes == 0)
    return make_error("region distance: no node has level <= 0, Omega does not meet the grid");
  if (signed_inside && inside_nodes == nodes)
    return make_error(
        "region distance: every node is inside Omega, so the signed distance has no boundary");

  std::array<double, 7> a{};  // weight times spacing: weighted units per index step
  for (int i = 0; i < d; ++i) a[i] = weights[i] * grid.axes[i].spacing();

  // Transform k gives the exact squared distance to B_k, the crossings on axis-k edges: its
  // first pass (along k) has them as sub-cell vertices, the others are ordinary passes,
  // which is exact because those crossings have node coordinates on every other axis. The
  // minimum over k is the squared distance to B (docs/distance_transform.md, section 2).
  // Uninitialised on purpose: every transform writes all of its array, and zero-filling
  // two arrays of the node count would cost as much as a pass.
  const auto n = static_cast<std::size_t>(nodes);
  std::unique_ptr<double[]> best(new double[n]), work;
  for (int k = 0; k < d; ++k) {
    double* v = best.get();
    if (k > 0) {
      if (!work) work.reset(new double[n]);
      v = work.get();
    }
    crossing_pass(grid, k, a[k], level.data(), v, threads);
    for (int j = d - 1; j >= 0; --j)
      if (j != k) detail::transform_pass(grid, j, a[j], v, nullptr, threads);
    if (k > 0) {
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads))
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(nodes); ++i)
        best[i] = std::min(best[i], work[i]);
    }
  }

  // Outside Omega the distance to S = B u {inside nodes} is the distance to B (a node
  // outside reaches any inside node p through a crossing no farther than p), inside it is 0
  // (unsigned) or minus the distance to B (signed). Where the grid has no crossing at all
  // (every node inside, unsigned), best is +inf and unused.
  std::vector<float> out(nodes);
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads))
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(nodes); ++i) {
    const bool in = inside(level[i]);
    if (in && !signed_inside) {
      out[i] = 0.0f;
      continue;
    }
    const auto dist = static_cast<float>(std::sqrt(best[i]));
    out[i] = in && dist > 0.0f ? -dist : dist;
  }
  return out;
}

}  // namespace csef::baker
