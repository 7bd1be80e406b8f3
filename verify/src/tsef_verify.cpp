#include "csef/verify/tsef_verify.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Core>

#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/tsef_file.hpp"
#include "csef/verify/tsef_brute_force.hpp"

namespace csef::verify {

Result<TsefVerifyReport> verify_tsef(const formats::FieldFile& file, const TsefVerifyOptions& o) {
  Result<fields::TsefDefinition> def = metadata::tsef_definition_from_file(file);
  if (!def) return make_error(def.error());
  const formats::Layer* reach = file.find_layer(metadata::kLayerReachable);
  const formats::Layer* q_star = file.find_layer(metadata::kLayerQStar);
  if (!reach || !q_star) return make_error("a tsef file needs the layers 'reachable' and 'q_star'");
  std::vector<std::uint64_t> reachable;
  for (std::uint64_t i = 0; i < reach->data.size(); ++i)
    if (reach->data[i] != 0.0f) reachable.push_back(i);
  if (reachable.empty()) return make_error("no reachable voxel");
  const fields::TsefDefinition& d = def.value();
  auto fk = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
    const fields::JointVector j = q;
    return fields::fk(d.model, j);
  };
  auto fe = [&](const Eigen::VectorXd& q) {
    const fields::JointVector j = q;
    return fields::evaluate(d.field, j).value;
  };
  const int dim = static_cast<int>(file.axes.size()), dof = def->dof();
  std::vector<std::uint64_t> stride(static_cast<std::size_t>(dim), 1);
  for (int a = dim - 2; a >= 0; --a)
    stride[a] = stride[a + 1] * static_cast<std::uint64_t>(file.axes[a + 1].axis.count);
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<std::size_t> pick(0, reachable.size() - 1);
  TsefVerifyReport r;
  const double step = o.step_deg * std::numbers::pi / 180.0;
  for (std::uint64_t s = 0; s < o.voxels; ++s) {
    const std::uint64_t i = reachable[pick(rng)];
    fields::TaskVector p(dim);
    for (int a = 0; a < dim; ++a)
      p[a] = file.axes[a].axis.node(
          static_cast<int>((i / stride[a]) % static_cast<std::uint64_t>(file.axes[a].axis.count)));
    Eigen::VectorXd q(dof);
    for (int j = 0; j < dof; ++j) q[j] = q_star->data[i * static_cast<std::uint64_t>(dof) + j];
    r.max_fk_error = std::max(r.max_fk_error, (fk(q) - (p - def->p0).cast<double>()).norm());
    for (int j = 0; j < dof; ++j)
      r.max_limit_excess =
          std::max({r.max_limit_excess, def->info().lower[j] - q[j], q[j] - def->info().upper[j]});
    r.max_qstar_mismatch =
        std::max(r.max_qstar_mismatch, std::abs(fe(q) - static_cast<double>(file.value.data[i])));
    BruteForceOptions bo;
    bo.step_rad = step;
    const double brute = brute_force_tsef(def.value(), p, bo);
    ++r.voxels;
    if (!std::isfinite(brute)) {
      ++r.brute_missed;
      continue;
    }
    const double baked = file.value.data[i];
    r.max_above = std::max(r.max_above, baked - brute);
    r.max_below = std::max(r.max_below, brute - baked);
  }
  // q* is stored as float32: 2^-24 relative on each angle moves the hand by ~1e-7 m.
  // Global: never above the brute force. Feasible: the value is f_e of a stored q* that
  // reaches p within the limits, so being below the brute force only means it stalled.
  // A lossy file's values are within quantize_error of the baked ones; q* is exact.
  const double e = o.quantize_error;
  const double value_tolerance = o.tolerance + e;
  r.passed = std::isfinite(value_tolerance) && e >= 0.0 && r.max_above <= value_tolerance &&
             r.max_qstar_mismatch <= value_tolerance && r.max_fk_error < 1e-5 &&
             r.max_limit_excess <= 1e-6 && r.brute_missed * 10 <= r.voxels;
  return r;
}

}  // namespace csef::verify
