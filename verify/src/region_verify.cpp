#include "csef/verify/region_verify.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <random>

#include "csef/baker/grid_spec.hpp"
#include "csef/baker/parallel_nodes.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/attributes.hpp"
#include "csef/metadata/csef_file.hpp"

namespace csef::verify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Float32 storage rounds each value by 2^-24 relative; the margin above it covers the
// double arithmetic of the transform and of the references (~1e-15 relative).
constexpr double kRounding = 6e-8;

// The assessor's region is defined on the upper limb only.
Result<fields::UpperLimb4> upper_limb_from_file(const formats::FieldFile& f) {
  Result<fields::ArmModel> arm = metadata::arm_from_file(f);
  if (!arm) return make_error(arm.error());
  const auto* ul4 = fields::model_as<fields::UpperLimb4>(arm.value());
  if (!ul4) return make_error("the file is not a 4-DoF upper-limb field");
  return *ul4;
}

// Is level l inside Omega? The baker's definition (distance_transform_region.cpp).
inline bool inside(double l) { return l <= 0.0; }

// A grid with the level sampled at its nodes, the same way the baker samples it.
struct Sampled {
  baker::GridSpec grid;
  std::vector<double> level;
  std::vector<std::uint64_t> stride;
  std::vector<double> a;  // weight times spacing per axis (weighted units per index step)

  int dim() const { return grid.dim(); }
  int index(std::uint64_t node, int k) const {
    return static_cast<int>((node / stride[k]) % static_cast<std::uint64_t>(grid.axes[k].count));
  }
};

Result<Sampled> sample(const fields::UpperLimb4& arm, const fields::RulaOptions& rula, double tau,
                       const fields::JointVector& lo, const fields::JointVector& hi,
                       const std::vector<int>& counts, const std::vector<double>& w, int threads) {
  Result<baker::GridSpec> grid = baker::make_grid(lo, hi, counts);
  if (!grid) return make_error(grid.error());
  Sampled s;
  s.grid = grid.value();
  const int d = s.dim();
  s.stride.assign(static_cast<std::size_t>(d), 1);
  for (int k = d - 2; k >= 0; --k)
    s.stride[k] = s.stride[k + 1] * static_cast<std::uint64_t>(counts[k + 1]);
  for (int k = 0; k < d; ++k) s.a.push_back(w[k] * s.grid.axes[k].spacing());
  s.level.resize(s.grid.node_count());
  std::atomic<std::uint64_t> bad{UINT64_MAX};
  baker::Progress quiet("", s.grid.node_count(), false);
  baker::parallel_rows(s.grid, threads, quiet, [&](std::uint64_t first, std::uint64_t count) {
    fields::JointVector q(d);
    for (std::uint64_t i = first; i < first + count; ++i) {
      s.grid.node(i, q.data());
      s.level[i] = fields::rula_level(arm, rula, tau, q);
      if (!std::isfinite(s.level[i])) {
        std::uint64_t expected = UINT64_MAX;
        bad.compare_exchange_strong(expected, i);
      }
    }
  });
  if (bad.load() != UINT64_MAX)
    return make_error("the surrogate is not finite at node " + std::to_string(bad.load()) +
                      " of the reference grid");
  return s;
}

// The crossings B of a sampled grid: on every edge between an inside and an outside node,
// where the linear interpolant of the level is 0, in weighted coordinates (D per point).
// edges (optional) receives (first node, axis, fraction t) of each.
struct Edge {
  std::uint64_t node;
  int axis;
  double t;
};
std::vector<double> crossings(const Sampled& s, const std::vector<double>& w,
                              std::vector<Edge>* edges) {
  const int d = s.dim();
  std::vector<double> pts, q(static_cast<std::size_t>(d));
  for (std::uint64_t i = 0; i < s.level.size(); ++i)
    for (int k = 0; k < d; ++k) {
      if (s.index(i, k) + 1 >= s.grid.axes[k].count) continue;
      const double l0 = s.level[i], l1 = s.level[i + s.stride[k]];
      if (inside(l0) == inside(l1)) continue;
      const double t = l0 / (l0 - l1);
      s.grid.node(i, q.data());
      for (int j = 0; j < d; ++j) pts.push_back(w[j] * q[j] + (j == k ? t * s.a[k] : 0.0));
      if (edges) edges->push_back({i, k, t});
    }
  return pts;
}

// Nodes of one side, in weighted coordinates.
std::vector<double> side_nodes(const Sampled& s, const std::vector<double>& w, bool in) {
  const int d = s.dim();
  std::vector<double> pts, q(static_cast<std::size_t>(d));
  for (std::uint64_t i = 0; i < s.level.size(); ++i) {
    if (inside(s.level[i]) != in) continue;
    s.grid.node(i, q.data());
    for (int j = 0; j < d; ++j) pts.push_back(w[j] * q[j]);
  }
  return pts;
}

// Exhaustive search: the weighted distance from u (weighted coordinates) to the nearest of pts.
double nearest(const double* u, const std::vector<double>& pts, int d) {
  double best = kInf;
  for (std::size_t p = 0; p < pts.size(); p += static_cast<std::size_t>(d)) {
    double d2 = 0;
    for (int k = 0; k < d; ++k) d2 += (u[k] - pts[p + k]) * (u[k] - pts[p + k]);
    best = std::min(best, d2);
  }
  return std::sqrt(best);
}

// Upper bound of the distance from the reference crossing p (weighted coordinates, on the
// fine edge e) to the file grid's set S (side `in`: inside nodes and crossings) or S'
// (!in: outside nodes and crossings): the nearest such point among the nodes and edges of
// the coarse cells around p, first its own cell, then the block of 3^D cells. +inf when
// neither holds one (a part of the region the file's grid does not resolve).
double distance_to_set(const Sampled& c, const std::vector<double>& w, const double* p,
                       const Sampled& f, const Edge& e, int refine, bool in) {
  const int d = c.dim();
  std::vector<int> cell(static_cast<std::size_t>(d));
  for (int k = 0; k < d; ++k) {
    const double fi = f.index(e.node, k) + (k == e.axis ? e.t : 0.0);
    cell[k] = std::min(static_cast<int>(std::floor(fi / refine)), c.grid.axes[k].count - 2);
  }
  std::vector<double> q(static_cast<std::size_t>(d));
  for (int grow = 0; grow <= 1; ++grow) {
    // Corners from cell - grow to cell + 1 + grow (clamped), their edges within the block.
    std::vector<int> lo(static_cast<std::size_t>(d)), hi(static_cast<std::size_t>(d));
    for (int k = 0; k < d; ++k) {
      lo[k] = std::max(0, cell[k] - grow);
      hi[k] = std::min(c.grid.axes[k].count - 1, cell[k] + 1 + grow);
    }
    std::vector<int> ix = lo;
    double best2 = kInf;
    for (;;) {
      std::uint64_t node = 0;
      for (int k = 0; k < d; ++k) node += static_cast<std::uint64_t>(ix[k]) * c.stride[k];
      const double l0 = c.level[node];
      c.grid.node(node, q.data());
      double base2 = 0.0;
      for (int k = 0; k < d; ++k) base2 += std::pow(w[k] * q[k] - p[k], 2);
      if (inside(l0) == in) best2 = std::min(best2, base2);
      for (int k = 0; k < d; ++k) {
        if (ix[k] + 1 > hi[k]) continue;
        const double l1 = c.level[node + c.stride[k]];
        if (inside(l0) == inside(l1)) continue;
        const double t = l0 / (l0 - l1);
        const double along = w[k] * q[k] + t * c.a[k] - p[k], at = w[k] * q[k] - p[k];
        best2 = std::min(best2, base2 - at * at + along * along);
      }
      int k = d - 1;
      while (k >= 0 && ix[k] == hi[k]) ix[k] = lo[k], --k;
      if (k < 0) break;
      ++ix[k];
    }
    if (best2 < kInf) return std::sqrt(best2);
  }
  return kInf;
}

}  // namespace

Result<RegionVerifyReport> verify_assessor_field(const formats::FieldFile& file,
                                                 const RegionVerifyOptions& options) {
  Result<fields::UpperLimb4> arm = upper_limb_from_file(file);
  if (!arm) return make_error(arm.error());
  Result<fields::RulaOptions> rula = metadata::rula_options_from_file(file);
  if (!rula) return make_error(rula.error());
  Result<std::vector<double>> tau = metadata::numbers_attribute(file, metadata::kTau);
  Result<std::vector<double>> w = metadata::numbers_attribute(file, metadata::kWeights);
  Result<std::vector<double>> sgn = metadata::numbers_attribute(file, metadata::kSigned);
  for (const auto* e : {&tau.error(), &w.error(), &sgn.error()})
    if (!e->empty()) return make_error(*e);
  const int d = static_cast<int>(file.axes.size());
  if (d != 4 || w->size() != 4) return make_error("the file is not a 4-DoF upper-limb field");
  for (double wi : *w)
    if (!std::isfinite(wi) || !(wi > 0)) return make_error("weights must be finite and > 0");
  if (tau->empty() || !std::isfinite(tau->front())) return make_error("tau must be finite");
  if (options.refine < 1) return make_error("refine must be >= 1");
  const bool signed_inside = !sgn->empty() && sgn->front() != 0.0;
  if (file.value.data.size() != file.node_count())
    return make_error("the value dataset does not have one value per node");

  // The file's grid and the reference grid, `refine` times finer over the same box (its
  // nodes include the file's), with the level sampled at every node.
  fields::JointVector lo(d), hi(d);
  std::vector<int> counts, fine_counts;
  for (int k = 0; k < d; ++k) {
    const runtime::Axis& a = file.axes[k].axis;
    lo[k] = a.min;
    hi[k] = a.max;
    counts.push_back(a.count);
    fine_counts.push_back((a.count - 1) * options.refine + 1);
  }
  Result<Sampled> coarse =
      sample(arm.value(), rula.value(), tau->front(), lo, hi, counts, *w, options.threads);
  if (!coarse) return make_error(coarse.error());
  Result<Sampled> fine =
      sample(arm.value(), rula.value(), tau->front(), lo, hi, fine_counts, *w, options.threads);
  if (!fine) return make_error(fine.error());
  const Sampled& c = coarse.value();
  const Sampled& f = fine.value();

  std::vector<Edge> coarse_edges, fine_edges;
  const std::vector<double> bc = crossings(c, *w, &coarse_edges);
  const std::vector<double> bf = crossings(f, *w, &fine_edges);
  const std::vector<double> in_nodes = side_nodes(c, *w, true);
  if (in_nodes.empty()) return make_error("no node of the grid is inside Omega");
  const std::vector<double> out_nodes =
      signed_inside ? side_nodes(c, *w, false) : std::vector<double>{};

  RegionVerifyReport r;
  r.crossings = coarse_edges.size();
  r.boundary_points = fine_edges.size();
  r.tolerance = options.tolerance;
  for (int k = 0; k < d; ++k) {
    r.a_max = std::max(r.a_max, c.a[k]);
    r.delta += c.a[k] * c.a[k];
  }
  r.delta = std::sqrt(r.delta);

  // The derived bounds of check 3 (docs/distance_transform.md). f = d(x, S), r = d(x, S_f);
  // outside Omega both are distances to their crossings. Below: r <= |x - s| + |s - p| for
  // f's nearest crossing s and any reference crossing p on s's edge (the edge's ends have
  // different signs on both grids, so it holds one). Above: f <= |x - p| + d(p, S) for r's
  // nearest reference crossing p.
  for (const Edge& e : coarse_edges) {
    double best = kInf;
    // The fine node of the edge's first node, and the fine edges along it.
    std::uint64_t fnode = 0;
    for (int k = 0; k < d; ++k)
      fnode += static_cast<std::uint64_t>(c.index(e.node, k) * options.refine) * f.stride[k];
    for (int j = 0; j < options.refine; ++j) {
      const std::uint64_t g = fnode + static_cast<std::uint64_t>(j) * f.stride[e.axis];
      const double l0 = f.level[g], l1 = f.level[g + f.stride[e.axis]];
      if (inside(l0) == inside(l1)) continue;
      const double pos = (j + l0 / (l0 - l1)) / options.refine;  // in coarse steps
      best = std::min(best, std::abs(pos - e.t) * c.a[e.axis]);
    }
    // No reference crossing on the edge (its ends rounded to the other side on the finer
    // grid): the a priori bound, the edge's inside end is within a step.
    r.bound_below = std::max(r.bound_below, best < kInf ? best : c.a[e.axis]);
  }
  for (std::size_t i = 0; i < fine_edges.size(); ++i) {
    const double* p = bf.data() + i * static_cast<std::size_t>(d);
    r.bound_above =
        std::max(r.bound_above, distance_to_set(c, *w, p, f, fine_edges[i], options.refine, true));
    if (signed_inside)
      r.bound_above = std::max(r.bound_above,
                               distance_to_set(c, *w, p, f, fine_edges[i], options.refine, false));
  }

  // 2. Lipschitz on every node pair within two cells.
  std::vector<runtime::Axis> axes;
  for (const auto& a : file.axes) axes.push_back(a.axis);
  // A lossy file's stored values are within e of the baked ones (0 for a lossless file).
  const double e = options.quantize_error;
  r.lipschitz = check_lipschitz(axes, file.value.data, *w, 2, signed_inside, options.threads,
                                std::isfinite(e) && e > 0.0 ? e : 0.0);

  // 1. and 3. at random nodes.
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<std::uint64_t> pick(0, file.node_count() - 1);
  double sum = 0.0;
  std::vector<double> q(static_cast<std::size_t>(d)), u(static_cast<std::size_t>(d));
  for (std::uint64_t s = 0; s < options.nodes; ++s) {
    const std::uint64_t i = pick(rng);
    c.grid.node(i, q.data());
    for (int k = 0; k < d; ++k) u[k] = (*w)[k] * q[k];
    const bool in = inside(c.level[i]);
    const double value = file.value.data[i];
    ++r.nodes;
    if (in && !signed_inside) {
      if (value != 0.0f) ++r.inside_mismatch;
      r.max_abs = std::max(r.max_abs, std::abs(value));
      r.set_max_abs = std::max(r.set_max_abs, std::abs(value));
      sum += std::abs(value);
      continue;
    }
    // Outside, d(x, S) = d(x, B); inside a signed field, |f| = d(x, S') = d(x, B).
    const double to_set = nearest(u.data(), bc, d);
    const double magnitude = in ? -value : value;
    const double e_set = std::abs(magnitude - to_set);
    r.set_max_abs = std::max(r.set_max_abs, e_set);
    if (!(e_set <= kRounding * to_set + 1e-12 + e)) ++r.set_mismatch;
    const double snapped = nearest(u.data(), in ? out_nodes : in_nodes, d);
    if (!(magnitude <= snapped * (1 + kRounding) + e)) ++r.above_inside_nodes;
    const double reference = nearest(u.data(), bf, d);
    const double above = magnitude - reference;
    const double slack = kRounding * std::max(magnitude, reference) + 1e-12 + e;
    if (options.tolerance >= 0
            ? !(std::abs(above) <= options.tolerance)
            : !(above <= r.bound_above + slack && -above <= r.bound_below + slack))
      ++r.region_mismatch;
    r.max_above = std::max(r.max_above, above);
    r.max_below = std::max(r.max_below, -above);
    r.max_abs = std::max(r.max_abs, std::abs(above));
    sum += std::abs(above);
  }
  r.mean_abs = r.nodes ? sum / static_cast<double>(r.nodes) : 0.0;

  // An infinite bound or tolerance (a part of the region the grid does not resolve, absurd
  // input) never passes.
  const bool finite = std::isnan(options.tolerance) ? false
                      : options.tolerance >= 0
                          ? std::isfinite(options.tolerance)
                          : std::isfinite(r.bound_above) && std::isfinite(r.bound_below);
  r.passed = finite && std::isfinite(e) && e >= 0.0 && r.region_mismatch == 0 &&
             r.inside_mismatch == 0 && r.set_mismatch == 0 && r.above_inside_nodes == 0 &&
             r.lipschitz.violations == 0;
  return r;
}

}  // namespace csef::verify
