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

using detail::kNoFeature;
using detail::LineBlock;

// Is node value l inside Omega? One definition for the crossings and the sign.
inline bool inside(double l) noexcept { return l <= 0.0; }

// Where the linear interpolant from l0 (t = 0) to l1 (t = 1) crosses zero, for an edge
// whose ends are on different sides. l0 - l1 != 0 there, and t is in [0, 1].
inline double crossing(double l0, double l1) noexcept { return l0 / (l0 - l1); }

// Per-thread buffers of the sub-cell pass.
struct CrossingScratch {
  std::vector<double> level, out, pos, zero;
  std::vector<std::uint64_t> id, features;
  std::vector<int> argmin;
  EnvelopeScratch envelope;
};

// The first pass of transform k: along axis k, the squared distance from every node to
// the crossings on its own line (parabola vertices at sub-cell positions, offset 0), and
// which crossing it is (id = edge's first node * dim + k).
void crossing_pass(const GridSpec& grid, int k, double a, const double* level, double* values,
                   std::uint64_t* features, int threads) {
  const auto d = static_cast<std::uint64_t>(grid.dim());
  std::vector<CrossingScratch> scratch(static_cast<std::size_t>(resolve_threads(threads)));
  detail::for_each_line_block(grid, k, threads, [&](const LineBlock& b, int thread) {
    CrossingScratch& s = scratch[static_cast<std::size_t>(thread)];
    const auto n = static_cast<std::size_t>(b.n);
    if (s.level.size() < detail::kLanes * n) {
      s.level.resize(detail::kLanes * n);
      s.out.resize(detail::kLanes * n);
      s.features.resize(detail::kLanes * n);
      s.pos.resize(n);
      s.zero.assign(n, 0.0);
      s.id.resize(n);
      s.argmin.resize(n);
    }
    detail::gather(level, b, s.level.data());
    for (int j = 0; j < b.lanes; ++j) {
      const double* l = s.level.data() + static_cast<std::ptrdiff_t>(j) * b.n;
      int m = 0;
      for (int i = 0; i + 1 < b.n; ++i) {
        if (inside(l[i]) == inside(l[i + 1])) continue;
        s.pos[m] = static_cast<double>(i) + crossing(l[i], l[i + 1]);
        s.id[m] = b.node(j, i) * d + static_cast<std::uint64_t>(k);
        ++m;
      }
      double* out = s.out.data() + static_cast<std::ptrdiff_t>(j) * b.n;
      std::uint64_t* f = s.features.data() + static_cast<std::ptrdiff_t>(j) * b.n;
      envelope_1d_points(s.pos.data(), s.zero.data(), m, b.n, a, out, s.argmin.data(), s.envelope);
      for (int i = 0; i < b.n; ++i) f[i] = s.argmin[i] < 0 ? kNoFeature : s.id[s.argmin[i]];
    }
    detail::scatter(s.out.data(), b, values);
    detail::scatter(s.features.data(), b, features);
  });
}

// The grid geometry the per-node correction needs.
struct Geometry {
  int d = 0;
  std::array<std::uint64_t, 7> stride{};  // node index step of each axis
  std::array<int, 7> count{};
  std::array<double, 7> a{};  // weight times spacing: weighted units per index step
  double rho2 = 0.0;          // acceptance radius^2 of the tangent plane (cell diagonal^2)
};

// d level / d index along axis j at node p: central, one-sided at the grid border.
inline double slope(const double* level, const Geometry& g, std::uint64_t p, int ip, int j) {
  const std::uint64_t s = g.stride[j];
  if (ip == 0) return level[p + s] - level[p];
  if (ip == g.count[j] - 1) return level[p] - level[p - s];
  return 0.5 * (level[p + s] - level[p - s]);
}

// Weighted distance from node x to the boundary near crossing `id`: the distance to the
// tangent plane at the crossing if x's foot on that plane is within rho of the crossing
// (the smooth case: plane and boundary agree to O(h^2)), else the distance to the crossing
// itself. Both are <= the distance to the crossing, and the plane is only trusted where
// its foot is near, which keeps a bad normal (an edge or corner of Omega) from making the
// result much smaller than the crossing distance (see docs: the bracket).
double boundary_distance(const double* level, const Geometry& g, std::uint64_t x,
                         std::uint64_t id) {
  const auto k = static_cast<int>(id % static_cast<std::uint64_t>(g.d));
  const std::uint64_t e0 = id / static_cast<std::uint64_t>(g.d), e1 = e0 + g.stride[k];
  const double l0 = level[e0], l1 = level[e1];
  const double t = crossing(l0, l1);

  std::array<int, 7> ix{}, ie{};
  for (int i = 0; i < g.d; ++i) {
    const auto c = static_cast<std::uint64_t>(g.count[i]);
    ix[i] = static_cast<int>((x / g.stride[i]) % c);
    ie[i] = static_cast<int>((e0 / g.stride[i]) % c);
  }
  std::array<double, 7> diff{}, grad{};
  double r2 = 0.0;
  for (int i = 0; i < g.d; ++i) {
    const double delta = static_cast<double>(ix[i] - ie[i]) - (i == k ? t : 0.0);
    diff[i] = g.a[i] * delta;
    r2 += diff[i] * diff[i];
  }
  // Gradient of level in weighted coordinates at the crossing: the edge's own slope along
  // k (exact for the interpolant that placed the crossing), the other components
  // interpolated along the edge from central differences at its two nodes.
  double gn2 = 0.0, gd = 0.0;
  for (int i = 0; i < g.d; ++i) {
    double s;
    if (i == k) {
      s = l1 - l0;
    } else {
      const double s0 = slope(level, g, e0, ie[i], i);
      const double s1 = slope(level, g, e1, ie[i], i);
      s = (1.0 - t) * s0 + t * s1;
    }
    grad[i] = s / g.a[i];
    gn2 += grad[i] * grad[i];
    gd += grad[i] * diff[i];
  }
  const double r = std::sqrt(r2);
  if (!(gn2 > 0.0) || !std::isfinite(gn2)) return r;
  const double plane = std::min(std::abs(gd) / std::sqrt(gn2), r);
  const double tangential2 = r2 - plane * plane;
  return tangential2 <= g.rho2 ? plane : r;
}

}  // namespace

Result<std::vector<float>> region_distance_field(const GridSpec& grid,
                                                 const std::vector<double>& level,
                                                 const fields::JointVector& weights,
                                                 bool signed_inside, int threads) {
  if (std::string bad = detail::check_grid(grid); !bad.empty()) return make_error(bad);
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

  Geometry g;
  g.d = d;
  for (int i = d - 1; i >= 0; --i) {
    g.stride[i] =
        i == d - 1 ? 1 : g.stride[i + 1] * static_cast<std::uint64_t>(grid.axes[i + 1].count);
    g.count[i] = grid.axes[i].count;
    g.a[i] = weights[i] * grid.axes[i].spacing();
    g.rho2 += g.a[i] * g.a[i];
  }

  // Transform k gives the exact squared distance to the crossings on axis-k edges: its
  // first pass (along k) has them as sub-cell vertices, the others are ordinary passes,
  // which is exact because those crossings have node coordinates on every other axis. The
  // minimum over k is the distance to all crossings; ties keep the lower k.
  // Uninitialised on purpose: every transform writes all of its arrays, and zero-filling
  // four arrays of the node count would cost as much as a pass.
  const auto n = static_cast<std::size_t>(nodes);
  std::unique_ptr<double[]> best(new double[n]), work;
  std::unique_ptr<std::uint64_t[]> best_id(new std::uint64_t[n]), work_id;
  for (int k = 0; k < d; ++k) {
    double* v = best.get();
    std::uint64_t* f = best_id.get();
    if (k > 0) {
      if (!work) {
        work.reset(new double[n]);
        work_id.reset(new std::uint64_t[n]);
      }
      v = work.get();
      f = work_id.get();
    }
    crossing_pass(grid, k, g.a[k], level.data(), v, f, threads);
    for (int j = d - 1; j >= 0; --j)
      if (j != k) detail::transform_pass(grid, j, g.a[j], v, f, threads);
    if (k > 0) {
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads))
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(nodes); ++i) {
        if (work[i] < best[i]) {
          best[i] = work[i];
          best_id[i] = work_id[i];
        }
      }
    }
  }

  std::vector<float> out(nodes);
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads))
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(nodes); ++i) {
    const auto x = static_cast<std::uint64_t>(i);
    const bool in = inside(level[x]);
    if (in && !signed_inside) {
      out[x] = 0.0f;
      continue;
    }
    const double dist = best_id[x] == kNoFeature
                            ? INFINITY  // unreachable: a grid with both sides has crossings
                            : boundary_distance(level.data(), g, x, best_id[x]);
    out[x] = static_cast<float>(in && dist > 0 ? -dist : dist);
  }
  return out;
}

}  // namespace csef::baker
