#include "csef/verify/region_verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "csef/baker/grid_spec.hpp"
#include "csef/baker/parallel_nodes.hpp"
#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/attributes.hpp"
#include "csef/metadata/csef_file.hpp"
#include "csef/fields/rula_surrogate.hpp"

namespace csef::verify {
namespace {

// The assessor's region is defined on the upper limb only.
Result<fields::UpperLimb4> upper_limb_from_file(const formats::FieldFile& f) {
  Result<fields::ArmModel> arm = metadata::arm_from_file(f);
  if (!arm) return make_error(arm.error());
  const auto* ul4 = std::get_if<fields::UpperLimb4>(&arm.value());
  if (!ul4) return make_error("the file is not a 4-DoF upper-limb field");
  return *ul4;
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
  const bool signed_inside = sgn->front() != 0.0;

  // The reference: the surrogate on a grid `refine` times finer over the same box.
  fields::JointVector lo(d), hi(d);
  std::vector<int> counts;
  double delta2 = 0.0, fine2 = 0.0;
  for (int k = 0; k < d; ++k) {
    const runtime::Axis& a = file.axes[k].axis;
    lo[k] = a.min;
    hi[k] = a.max;
    counts.push_back((a.count - 1) * options.refine + 1);
    delta2 += std::pow((*w)[k] * a.spacing(), 2);
    fine2 += std::pow((*w)[k] * a.spacing() / options.refine, 2);
  }
  Result<baker::GridSpec> fine = baker::make_grid(lo, hi, counts);
  if (!fine) return make_error(fine.error());
  const std::uint64_t n = fine->node_count();
  std::vector<std::uint8_t> inside(n);
  baker::Progress quiet("", n, false);
  baker::parallel_rows(fine.value(), options.threads, quiet, [&](std::uint64_t first, std::uint64_t count) {
    fields::JointVector q(d);
    for (std::uint64_t i = first; i < first + count; ++i) {
      fine->node(i, q.data());
      Result<fields::RulaSurrogate> s = fields::rula_surrogate(arm.value(), q.head<4>(), rula.value());
      inside[i] = s && s->value <= tau->front();
    }
  });
  // Boundary nodes of both sides: a node with an axis neighbour on the other side.
  std::vector<std::uint64_t> stride(d, 1);
  for (int k = d - 2; k >= 0; --k) stride[k] = stride[k + 1] * static_cast<std::uint64_t>(counts[k + 1]);
  std::vector<double> in_pts, out_pts;
  for (std::uint64_t i = 0; i < n; ++i) {
    bool edge = false;
    for (int k = 0; k < d && !edge; ++k) {
      const std::uint64_t ik = (i / stride[k]) % static_cast<std::uint64_t>(counts[k]);
      if (ik > 0 && inside[i - stride[k]] != inside[i]) edge = true;
      if (ik + 1 < static_cast<std::uint64_t>(counts[k]) && inside[i + stride[k]] != inside[i]) edge = true;
    }
    if (!edge) continue;
    double q[4];
    fine->node(i, q);
    auto& dst = inside[i] ? in_pts : out_pts;
    for (int k = 0; k < d; ++k) dst.push_back(q[k] * (*w)[k]);  // pre-weighted
  }
  if (in_pts.empty()) return make_error("the reference grid has no node inside Omega");

  RegionVerifyReport r;
  r.boundary_points = (in_pts.size() + out_pts.size()) / d;
  r.bound = std::sqrt(delta2) + std::sqrt(fine2);
  r.tolerance = options.tolerance >= 0 ? options.tolerance : r.bound;
  std::mt19937_64 rng(options.seed);
  const std::uint64_t coarse_n = file.node_count();
  std::uniform_int_distribution<std::uint64_t> pick(0, coarse_n - 1);
  std::vector<std::uint64_t> coarse_stride(d, 1);
  for (int k = d - 2; k >= 0; --k)
    coarse_stride[k] = coarse_stride[k + 1] * static_cast<std::uint64_t>(file.axes[k + 1].axis.count);
  double sum = 0.0;
  for (std::uint64_t s = 0; s < options.nodes; ++s) {
    const std::uint64_t i = pick(rng);
    double u[4];
    std::uint64_t fine_index = 0;
    for (int k = 0; k < d; ++k) {
      const auto ik = (i / coarse_stride[k]) % static_cast<std::uint64_t>(file.axes[k].axis.count);
      u[k] = file.axes[k].axis.node(static_cast<int>(ik)) * (*w)[k];
      fine_index += ik * static_cast<std::uint64_t>(options.refine) * stride[k];
    }
    const bool in = inside[fine_index] != 0;  // coarse nodes are fine nodes
    const std::vector<double>& target = in ? out_pts : in_pts;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < target.size(); p += 4) {
      double d2 = 0;
      for (int k = 0; k < 4; ++k) d2 += (u[k] - target[p + k]) * (u[k] - target[p + k]);
      best = std::min(best, d2);
    }
    double reference = in ? 0.0 : std::sqrt(best);
    if (in && signed_inside) reference = target.empty() ? 0.0 : -std::sqrt(best);
    const double value = file.value.data[i];
    if (in && !signed_inside && value != 0.0f) ++r.inside_mismatch;
    const double e = std::abs(value - reference);
    r.max_abs = std::max(r.max_abs, e);
    sum += e;
    ++r.nodes;
  }
  r.mean_abs = r.nodes ? sum / static_cast<double>(r.nodes) : 0.0;
  // A bound made infinite (or NaN) by absurd metadata would pass anything: never PASS then.
  r.passed = std::isfinite(r.tolerance) && r.max_abs <= r.tolerance;
  return r;
}

}  // namespace csef::verify
