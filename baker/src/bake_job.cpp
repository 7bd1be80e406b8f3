#include "csef/baker/bake_job.hpp"

#include "csef/baker/bake_region.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/fields/rula_optimum.hpp"
#include "csef/fields/rula_surrogate.hpp"

namespace csef::baker {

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

namespace {

// The assessor scores the upper limb only (the registry's rula models).
Result<const fields::UpperLimb4*> assessed_arm(const BakeJob& job, const fields::ArmModel& model) {
  const auto* arm = std::get_if<fields::UpperLimb4>(&model);
  if (!arm || !job.assessor)
    return make_error("the assessor needs model " +
                      fields::model_names([](const fields::ModelEntry& e) { return e.rula; }));
  return arm;
}

}  // namespace

Result<fields::TsefDefinition> tsef_definition(const BakeJob& job, fields::Side side) {
  fields::TsefDefinition def;
  Result<fields::ArmModel> model = arm_model(job, side);
  if (!model) return make_error(model.error());
  def.model = model.value();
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

Result<std::vector<CsefArmBake>> bake_csef_job(const BakeJob& job, const BakeOptions& options) {
  std::vector<CsefArmBake> bakes;
  for (fields::Side side : job.arms) {
    Result<fields::ArmModel> model = arm_model(job, side);
    if (!model) return with_context(job.path, model);
    const fields::ModelInfo& info = fields::info(model.value());
    Result<GridSpec> grid = make_grid(info.lower, info.upper, job.points);
    if (!grid) return with_context(job.path, grid);
    CsefArmBake b;
    b.side = side;
    b.model = model.value();
    b.csef = job.csef;
    const fields::UpperLimb4* arm = nullptr;
    if (job.q_opt_from_assessor || job.region_from_assessor()) {
      Result<const fields::UpperLimb4*> a = assessed_arm(job, b.model);
      if (!a) return with_context(job.path, a);
      arm = a.value();
      // The region's most ergonomic posture, recorded (and the centre of a point/ball region).
      Result<fields::JointVector> q =
          fields::assessor_optimum(*arm, info.lower, info.upper, job.assessor->rula);
      if (!q) return make_error(job.path + ": q_opt from the assessor: " + q.error());
      b.csef.region.center = q.value();
    }
    Result<BakedField> baked = make_error("unreachable");
    if (job.region_from_assessor()) {
      const AssessorRegion assessor = *job.assessor;
      baked = bake_level_region(
          [&](const fields::JointVector& q) {
            return fields::rula_level(*arm, assessor.rula, assessor.tau, q);
          },
          job.csef.weights, job.csef.signed_inside, grid.value(), options);
    } else {
      baked = bake_csef(b.csef, grid.value(), options);
    }
    if (!baked) return with_context(job.path, baked);
    b.field = std::move(baked.value());
    bakes.push_back(std::move(b));
  }
  return bakes;
}

Result<std::vector<TsefArmBake>> bake_tsef_job(const BakeJob& job, const TsefBakeOptions& options) {
  std::vector<TsefArmBake> bakes;
  for (fields::Side side : job.arms) {
    Result<fields::TsefDefinition> def = tsef_definition(job, side);
    if (!def) return with_context(job.path, def);
    Result<GridSpec> grid = tsef_grid(def.value(), job.spacing);
    if (!grid) return with_context(job.path, grid);
    Result<TsefBake> bake = bake_tsef(def.value(), grid.value(), options);
    if (!bake) return with_context(job.path, bake);
    bakes.push_back({side, std::move(bake.value())});
  }
  return bakes;
}

}  // namespace csef::baker
