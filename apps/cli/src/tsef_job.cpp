#include "csef/cli/tsef_job.hpp"

#include <cmath>

#include "csef/baker/bake_tsef_switches.hpp"
#include "csef/cli/bake_job.hpp"
#include "csef/cli/field_metadata.hpp"
#include "csef/fields/planar_arm.hpp"
#include "csef/fields/rula_optimum.hpp"

namespace csef::cli {
namespace {

std::vector<float> widen(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

}  // namespace

Result<baker::GridSpec> octomap_aligned_grid(const fields::TsefDefinition& def, double h) {
  fields::TaskVector lo, hi;
  fields::reach_box(def, lo, hi);
  fields::JointVector a(lo.size()), b(lo.size());
  std::vector<int> counts;
  for (int i = 0; i < lo.size(); ++i) {
    const double k0 = std::floor(lo[i] / h - 0.5), k1 = std::ceil(hi[i] / h - 0.5);
    a[i] = (k0 + 0.5) * h;
    b[i] = (k1 + 0.5) * h;
    if (k1 - k0 + 1 > 65535) return make_error("grid.spacing: too fine for the reach box");
    counts.push_back(static_cast<int>(k1 - k0 + 1));
  }
  return baker::make_grid(a, b, counts);
}

Result<fields::TsefDefinition> tsef_definition(const BakeConfig& c, fields::Side side) {
  fields::TsefDefinition def;
  if (c.model == "planar2") {
    def.model = fields::PlanarArm2();
  } else {
    def.model = upper_limb(c, side);
  }
  def.field = c.csef;
  if (c.q_opt_from_assessor) {
    const fields::UpperLimb4 arm = upper_limb(c, side);
    Result<fields::JointVector> q =
        fields::assessor_optimum(arm, arm.info().lower, arm.info().upper, c.assessor->rula);
    if (!q) return make_error("q_opt from the assessor: " + q.error());
    def.field.region.center = q.value();
  }
  def.p0 = fields::TaskVector(static_cast<Eigen::Index>(c.p0.size()));
  for (std::size_t i = 0; i < c.p0.size(); ++i) def.p0[static_cast<Eigen::Index>(i)] = c.p0[i];
  if (std::string bad = fields::validate(def); !bad.empty()) return make_error(bad);
  return def;
}

formats::FieldFile make_tsef_file(const BakeConfig& c, fields::Side side, const baker::TsefBake& b) {
  const std::vector<std::uint8_t> switches = baker::flag_branch_switches(b);
  formats::FieldFile f;
  f.kind = "tsef";
  static const char* const names[] = {"x", "y", "z"};
  static const char* const long_names[] = {"task-space x (forward)", "task-space y (left)",
                                           "task-space z (up)"};
  for (int i = 0; i < b.task_dim; ++i)
    f.axes.push_back({names[i], "m", long_names[i], b.grid.axes[i]});
  f.value = {"value", "rad",
             "task-space ergonomic field F_e (min of f_e over the IK solutions; penalty if unreachable)",
             1, b.value};
  f.gradient = formats::Layer{"gradient", "rad m-1",
                              "analytic gradient of F_e: grad f_e(q*)^T J#_lambda", b.task_dim,
                              b.gradient};
  f.extra_layers.push_back({"q_star", "rad", "ergonomic projection q*(p), the minimiser", b.dof, b.q_star});
  f.extra_layers.push_back({"branch_count", "1", "distinct feasible IK branches (planar2) or swivel arcs", 1,
                            widen(b.branch_count)});
  f.extra_layers.push_back({"runner_up", "rad", "best f_e on the runner-up branch (penalty if fewer than 2)",
                            1, b.runner_up});
  f.extra_layers.push_back({"reachable", "1", "1 reachable within the joint limits, 0 not", 1,
                            widen(b.reachable)});
  f.extra_layers.push_back({"branch_switch", "1",
                            "1 where the best IK branch changes (F_e has a kink, q* jumps)", 1,
                            widen(switches)});
  const fields::TsefDefinition& d = b.definition;
  const fields::ModelInfo& model = d.info();
  auto& a = f.attributes;
  a.push_back({"field_definition",
               std::string("F_e(p) = min over q in Omega_0 with FK(q) = p - p0 of f_e(q)")});
  a.push_back({"model", model.name});
  a.push_back({"model_dof", static_cast<std::int64_t>(model.dof)});
  a.push_back({"joint_names", model.joint_names});
  a.push_back({"joint_lower", fields::to_std_vector(model.lower)});
  a.push_back({"joint_upper", fields::to_std_vector(model.upper)});
  a.push_back({"subject", c.subject.name});
  if (model.name == "upper_limb4") {
    const fields::ArmSegments s = std::get<fields::UpperLimb4>(d.model).segments();
    a.push_back({"subject_height_m", c.subject.height});
    a.push_back({"upper_arm_length_m", s.upper_arm});
    a.push_back({"forearm_length_m", s.forearm});
    a.push_back({"arm", std::string(side == fields::Side::Right ? "right" : "left")});
  } else {
    const auto& arm = std::get<fields::PlanarArm2>(d.model);
    a.push_back({"link_lengths_m", std::vector<double>{arm.l1(), arm.l2()}});
  }
  a.push_back({"task", c.task});
  if (!c.targets.empty()) a.push_back({"task_targets_m", c.targets});
  a.push_back({"p0", std::vector<double>(d.p0.data(), d.p0.data() + d.p0.size())});
  a.push_back({"penalty", d.penalty});
  a.push_back({"q_fill", d.q_fill});
  a.push_back({"damping_lambda_m", d.damping});
  a.push_back({"swivel_samples", static_cast<std::int64_t>(d.swivel_samples)});
  a.push_back({"region", std::string(fields::to_string(d.field.region.kind))});
  if (d.field.region.kind != fields::RegionKind::Box) a.push_back({"q_opt", fields::to_std_vector(d.field.region.center)});
  if (c.q_opt_from_assessor) a.push_back({"q_opt_source", std::string("assessor")});
  if (d.field.region.kind == fields::RegionKind::Ball) a.push_back({"epsilon", d.field.region.epsilon});
  if (d.field.region.kind == fields::RegionKind::Box) {
    a.push_back({"box_lower", fields::to_std_vector(d.field.region.lower)});
    a.push_back({"box_upper", fields::to_std_vector(d.field.region.upper)});
  }
  a.push_back({"weights", fields::to_std_vector(d.field.weights)});
  a.push_back({"signed", static_cast<std::int64_t>(d.field.signed_inside ? 1 : 0)});
  a.push_back({"grid_spacing", b.grid.spacing()});
  a.push_back({"max_fk_error_m", b.stats.max_fk_error});
  append_provenance(a, c);
  return f;
}

Result<std::vector<TsefProduct>> tsef_job(const BakeConfig& c, const std::string& output,
                                          const baker::TsefBakeOptions& options) {
  std::vector<TsefProduct> products;
  for (fields::Side side : c.arms) {
    Result<fields::TsefDefinition> def = tsef_definition(c, side);
    if (!def) return make_error(c.path + ": " + def.error());
    Result<baker::GridSpec> grid = octomap_aligned_grid(def.value(), c.spacing);
    if (!grid) return make_error(c.path + ": " + grid.error());
    Result<baker::TsefBake> bake = baker::bake_tsef(def.value(), grid.value(), options);
    if (!bake) return make_error(c.path + ": " + bake.error());
    TsefProduct p;
    p.side = side;
    p.path = arm_output_path(output, side, c.arms.size() > 1);
    p.stats = bake->stats;
    p.file = make_tsef_file(c, side, bake.value());
    products.push_back(std::move(p));
  }
  return products;
}

}  // namespace csef::cli
