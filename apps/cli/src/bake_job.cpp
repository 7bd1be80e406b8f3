#include "csef/cli/bake_job.hpp"

#include <limits>

#include "csef/baker/bake_region.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/cli/field_metadata.hpp"
#include "csef/fields/rula_optimum.hpp"
#include "csef/fields/rula_surrogate.hpp"

namespace csef::cli {

std::string arm_output_path(const std::string& path, fields::Side side, bool several) {
  if (!several) return path;
  const std::string suffix = side == fields::Side::Right ? "_right" : "_left";
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + suffix;
  return path.substr(0, dot) + suffix + path.substr(dot);
}

double rula_level(const fields::UpperLimb4& arm, const AssessorConfig& assessor,
                  const fields::JointVector& q) noexcept {
  Result<fields::RulaSurrogate> s = fields::rula_surrogate(arm, q.head<4>(), assessor.rula);
  // Options were validated with the config and q is a finite grid node, so this cannot fail;
  // a NaN would still be caught by bake_level_region and named.
  return s ? s->value - assessor.tau : std::numeric_limits<double>::quiet_NaN();
}

Result<std::vector<BakeProduct>> bake_job(const BakeConfig& c, const std::string& output,
                                          const baker::BakeOptions& options) {
  std::vector<BakeProduct> products;
  for (fields::Side side : c.arms) {
    BakeConfig one = c;
    one.subject.side = side;
    Result<fields::ModelInfo> model = model_info(one);
    if (!model) return make_error(c.path + ": " + model.error());
    BakeDescription used{model.value(), side, c.csef, c.region_from_assessor};
    Result<baker::GridSpec> grid = baker::make_grid(model->lower, model->upper, c.points);
    if (!grid) return make_error(c.path + ": " + grid.error());
    const fields::UpperLimb4 arm =
        c.model == "upper_limb4" ? upper_limb(c, side) : fields::UpperLimb4();
    if (c.q_opt_from_assessor || c.region_from_assessor) {
      // The region's most ergonomic posture, recorded (and the centre of a point/ball region).
      Result<fields::JointVector> q =
          fields::assessor_optimum(arm, model->lower, model->upper, c.assessor->rula);
      if (!q) return make_error(c.path + ": q_opt from the assessor: " + q.error());
      used.csef.region.center = q.value();
    }
    Result<baker::BakedField> baked = make_error("unreachable");
    if (c.region_from_assessor) {
      const AssessorConfig assessor = *c.assessor;
      baked = baker::bake_level_region(
          [&](const fields::JointVector& q) { return rula_level(arm, assessor, q); },
          c.csef.weights, c.csef.signed_inside, grid.value(), options);
    } else {
      baked = baker::bake_csef(used.csef, grid.value(), options);
    }
    if (!baked) return make_error(c.path + ": " + baked.error());
    BakeProduct p;
    p.side = side;
    p.path = arm_output_path(output, side, c.arms.size() > 1);
    p.stats = baked->stats;
    p.file = make_csef_file(c, used, std::move(baked.value()));
    products.push_back(std::move(p));
  }
  return products;
}

}  // namespace csef::cli
