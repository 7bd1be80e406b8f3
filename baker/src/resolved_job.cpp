// From a BakeJob to its models, definitions and grids, once (resolved_job.hpp), and the
// per-arm look-ups of bake_job.hpp built on the same steps.
#include "csef/baker/resolved_job.hpp"

#include "csef/fields/rula_optimum.hpp"

namespace csef::baker {
namespace {

// The assessor scores the upper limb only (the registry's rula models).
Result<const fields::UpperLimb4*> assessed_arm(const BakeJob& job, const fields::ArmModel& model) {
  const auto* arm = fields::model_as<fields::UpperLimb4>(model);
  if (!arm || !job.assessor)
    return make_error("the assessor needs model " +
                      fields::model_names([](const fields::ModelEntry& e) { return e.rula; }));
  return arm;
}

// The TSEF definition of one arm whose model is built. Errors without the job's path.
Result<fields::TsefDefinition> tsef_definition_of(const BakeJob& job, fields::ArmModel model) {
  fields::TsefDefinition def;
  def.model = std::move(model);
  def.field = job.csef;
  if (job.q_opt_from_assessor) {
    Result<const fields::UpperLimb4*> arm = assessed_arm(job, def.model);
    if (!arm) return make_error(arm.error());
    const fields::ModelInfo& info = (*arm)->info();
    Result<fields::JointVector> q =
        fields::assessor_optimum(**arm, info.lower, info.upper, job.assessor->rula);
    if (!q) return make_error("q_opt from the assessor: " + q.error());
    def.field.region.center = q.value();
  }
  def.p0 = fields::TaskVector(static_cast<Eigen::Index>(job.p0.size()));
  for (std::size_t i = 0; i < job.p0.size(); ++i) def.p0[static_cast<Eigen::Index>(i)] = job.p0[i];
  if (Result<void> ok = fields::validate(def); !ok) return make_error(ok.error());
  return def;
}

// One arm of a kind-csef job: its model, the grid over its limits, q_opt from the assessor.
Result<ResolvedArm> resolve_csef_arm(const BakeJob& job, fields::Side side) {
  Result<fields::ArmModel> model = arm_model(job, side);
  if (!model) return with_context(job.path, model);
  const fields::ModelInfo& info = fields::info(model.value());
  Result<GridSpec> grid = make_grid(info.lower, info.upper, job.points);
  if (!grid) return with_context(job.path, grid);
  ResolvedArm a;
  a.side = side;
  a.model = model.value();
  a.csef = job.csef;
  a.grid = std::move(grid.value());
  if (job.q_opt_from_assessor || job.region_from_assessor()) {
    Result<const fields::UpperLimb4*> arm = assessed_arm(job, a.model);
    if (!arm) return with_context(job.path, arm);
    // The region's most ergonomic posture, recorded (and the centre of a point/ball region).
    Result<fields::JointVector> q =
        fields::assessor_optimum(**arm, info.lower, info.upper, job.assessor->rula);
    if (!q) return make_error(job.path + ": q_opt from the assessor: " + q.error());
    a.csef.region.center = q.value();
  }
  return a;
}

// One arm of a kind-tsef job: its TSEF definition and the task-space grid.
Result<ResolvedArm> resolve_tsef_arm(const BakeJob& job, fields::Side side) {
  Result<fields::TsefDefinition> def = tsef_definition(job, side);
  if (!def) return with_context(job.path, def);
  Result<GridSpec> grid = tsef_grid(def.value(), job.spacing);
  if (!grid) return with_context(job.path, grid);
  ResolvedArm a;
  a.side = side;
  a.model = def->model;
  a.csef = def->field;
  a.tsef = std::move(def.value());
  a.grid = std::move(grid.value());
  return a;
}

}  // namespace

std::string_view to_string(FieldKind kind) noexcept {
  return kind == FieldKind::Tsef ? "tsef" : "csef";
}

std::optional<FieldKind> field_kind_from_string(std::string_view name) noexcept {
  for (FieldKind k : {FieldKind::Csef, FieldKind::Tsef})
    if (to_string(k) == name) return k;
  return std::nullopt;
}

Result<fields::ArmModel> arm_model(const BakeJob& job, fields::Side side) {
  const fields::ModelEntry* model = fields::find_model(job.model);
  if (!model)
    return make_error("unknown model '" + job.model + "' (expected " + fields::model_names() + ")");
  fields::Subject subject = job.subject;
  subject.side = side;
  return model->from_subject(subject);
}

Result<fields::ModelInfo> model_info(const BakeJob& job) {
  Result<fields::ArmModel> m = arm_model(job, job.subject.side);
  if (!m) return make_error(m.error());
  return fields::info(m.value());
}

Result<fields::TsefDefinition> tsef_definition(const BakeJob& job, fields::Side side) {
  Result<fields::ArmModel> model = arm_model(job, side);
  if (!model) return make_error(model.error());
  return tsef_definition_of(job, std::move(model.value()));
}

Result<ResolvedJob> resolve_job(const BakeJob& job) {
  const std::optional<FieldKind> kind = field_kind_from_string(job.kind);
  if (!kind)
    return make_error((job.path.empty() ? "" : job.path + ": ") + "unknown field kind '" +
                      job.kind + "' (expected csef or tsef)");
  ResolvedJob r;
  r.definition = job;
  r.kind = *kind;
  r.region = job.csef.region.kind;
  for (fields::Side side : job.arms) {
    Result<ResolvedArm> arm =
        r.kind == FieldKind::Tsef ? resolve_tsef_arm(job, side) : resolve_csef_arm(job, side);
    if (!arm) return make_error(arm.error());
    r.arms.push_back(std::move(arm.value()));
  }
  return r;
}

}  // namespace csef::baker
