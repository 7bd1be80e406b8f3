#include "csef/cli/field_metadata.hpp"

#include <ctime>

namespace csef::cli {
namespace {

std::vector<double> to_std(const fields::JointVector& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

fields::JointVector to_joints(const std::vector<double>& v) {
  fields::JointVector j(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) j[static_cast<Eigen::Index>(i)] = v[i];
  return j;
}

}  // namespace

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

formats::FieldFile make_csef_file(const BakeConfig& c, const fields::ModelInfo& model,
                                  baker::BakedField baked) {
  formats::FieldFile f;
  f.kind = "csef";
  const int d = baked.grid.dim();
  for (int i = 0; i < d; ++i)
    f.axes.push_back({model.joint_names[i], "rad", model.joint_long_names[i], baked.grid.axes[i]});
  f.value = {"value", "rad", "ergonomic field f_e (weighted joint-space distance to Omega)", 1,
             std::move(baked.values)};
  if (!baked.gradients.empty())
    f.gradient = formats::Layer{"gradient", "1", "gradient of f_e with respect to q", d,
                                std::move(baked.gradients)};
  using formats::Attribute;
  const fields::CsefDefinition& e = c.csef;
  auto& a = f.attributes;
  a.push_back({"field_definition", std::string("f_e(q) = min over q' in Omega of ||W (q - q')||")});
  a.push_back({"model", model.name});
  a.push_back({"model_dof", static_cast<std::int64_t>(model.dof)});
  a.push_back({"joint_names", model.joint_names});
  a.push_back({"joint_long_names", model.joint_long_names});
  a.push_back({"joint_lower", to_std(model.lower)});
  a.push_back({"joint_upper", to_std(model.upper)});
  a.push_back({"subject", c.subject.name});
  if (model.name == "upper_limb4") {
    const fields::ArmSegments s = c.subject.segments();
    a.push_back({"subject_height_m", c.subject.height});
    a.push_back({"upper_arm_length_m", s.upper_arm});
    a.push_back({"forearm_length_m", s.forearm});
    a.push_back({"arm", std::string(c.subject.side == fields::Side::Right ? "right" : "left")});
  }
  a.push_back({"task", c.task});
  a.push_back({"region", std::string(fields::to_string(e.region.kind))});
  if (e.region.kind != fields::RegionKind::Box) a.push_back({"q_opt", to_std(e.region.center)});
  if (e.region.kind == fields::RegionKind::Ball) a.push_back({"epsilon", e.region.epsilon});
  if (e.region.kind == fields::RegionKind::Box) {
    a.push_back({"box_lower", to_std(e.region.lower)});
    a.push_back({"box_upper", to_std(e.region.upper)});
  }
  a.push_back({"weights", to_std(e.weights)});
  a.push_back({"signed", static_cast<std::int64_t>(e.signed_inside ? 1 : 0)});
  a.push_back({"grid_spacing", baked.grid.spacing()});
  a.push_back({"tool", std::string("csef")});
  a.push_back({"tool_version", std::string(kToolVersion)});
  a.push_back({"created_utc", utc_now()});
  a.push_back({"config_file", c.path});
  a.push_back({"config_text", c.text});
  return f;
}

Result<std::vector<double>> numbers_attribute(const formats::FieldFile& file,
                                              const std::string& name) {
  const formats::Attribute* a = file.find_attribute(name);
  if (!a) return make_error("attribute '" + name + "' is missing");
  if (const auto* v = std::get_if<std::vector<double>>(&a->value)) return *v;
  if (const auto* v = std::get_if<double>(&a->value)) return std::vector<double>{*v};
  if (const auto* v = std::get_if<std::int64_t>(&a->value))
    return std::vector<double>{static_cast<double>(*v)};
  return make_error("attribute '" + name + "' is not numeric");
}

Result<std::string> string_attribute(const formats::FieldFile& file, const std::string& name) {
  const formats::Attribute* a = file.find_attribute(name);
  if (!a) return make_error("attribute '" + name + "' is missing");
  if (const auto* v = std::get_if<std::string>(&a->value)) return *v;
  return make_error("attribute '" + name + "' is not a string");
}

Result<fields::CsefDefinition> csef_from_file(const formats::FieldFile& file) {
  const auto d = static_cast<std::size_t>(file.axes.size());
  auto joints = [&](const std::string& name) -> Result<fields::JointVector> {
    Result<std::vector<double>> v = numbers_attribute(file, name);
    if (!v) return make_error(v.error());
    if (v->size() != d)
      return make_error("attribute '" + name + "' has " + std::to_string(v->size()) +
                        " entries, the grid has " + std::to_string(d) + " axes");
    return to_joints(*v);
  };
  fields::CsefDefinition e;
  Result<std::string> region = string_attribute(file, "region");
  if (!region) return make_error(region.error());
  Result<fields::JointVector> w = joints("weights");
  if (!w) return make_error(w.error());
  e.weights = w.value();
  if (region.value() == "box") {
    Result<fields::JointVector> lo = joints("box_lower"), hi = joints("box_upper");
    if (!lo) return make_error(lo.error());
    if (!hi) return make_error(hi.error());
    e.region = fields::Region::box(lo.value(), hi.value());
  } else if (region.value() == "point" || region.value() == "ball") {
    Result<fields::JointVector> c = joints("q_opt");
    if (!c) return make_error(c.error());
    double eps = 0.0;
    if (region.value() == "ball") {
      Result<std::vector<double>> ev = numbers_attribute(file, "epsilon");
      if (!ev) return make_error(ev.error());
      if (ev->size() != 1) return make_error("attribute 'epsilon' must be one number");
      eps = ev->front();
    }
    e.region = region.value() == "ball" ? fields::Region::ball(c.value(), eps)
                                        : fields::Region::point(c.value());
  } else {
    return make_error("attribute 'region' = '" + region.value() + "' is not point, ball or box");
  }
  Result<std::vector<double>> s = numbers_attribute(file, "signed");
  if (!s) return make_error(s.error());
  e.signed_inside = !s->empty() && s->front() != 0.0;
  if (std::string bad = fields::validate(e); !bad.empty()) return make_error(bad);
  return e;
}

}  // namespace csef::cli
