#include "csef/fields/region.hpp"

#include <cmath>
#include <string>

namespace csef::fields {

std::string_view to_string(RegionKind kind) noexcept {
  switch (kind) {
    case RegionKind::Point:
      return "point";
    case RegionKind::Ball:
      return "ball";
    case RegionKind::Box:
      return "box";
    case RegionKind::LevelSet:
      return "assessor";
  }
  return "unknown";
}

std::optional<RegionKind> region_kind_from_string(std::string_view name) noexcept {
  for (RegionKind k : {RegionKind::Point, RegionKind::Ball, RegionKind::Box, RegionKind::LevelSet})
    if (to_string(k) == name) return k;
  return std::nullopt;
}

Region Region::point(const JointVector& q_opt) {
  Region r;
  r.kind = RegionKind::Point;
  r.center = q_opt;
  return r;
}

Region Region::ball(const JointVector& q_opt, double epsilon) {
  Region r;
  r.kind = RegionKind::Ball;
  r.center = q_opt;
  r.epsilon = epsilon;
  return r;
}

Region Region::box(const JointVector& lower, const JointVector& upper) {
  Region r;
  r.kind = RegionKind::Box;
  r.lower = lower;
  r.upper = upper;
  return r;
}

int Region::dim() const noexcept {
  return static_cast<int>(kind == RegionKind::Box ? lower.size() : center.size());
}

Result<void> validate(const Region& r, int n) {
  if (r.kind == RegionKind::Box) {
    if (r.lower.size() != n || r.upper.size() != n)
      return make_error("region box: lower/upper need " + std::to_string(n) + " entries");
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(r.lower[i]) || !std::isfinite(r.upper[i]) || r.lower[i] > r.upper[i])
        return make_error("region box: axis " + std::to_string(i + 1) +
                          " needs finite lower <= upper");
    }
    return {};
  }
  if (r.center.size() != n)
    return make_error("q_opt: " + std::to_string(r.center.size()) + " entries, weights have " +
                      std::to_string(n));
  if (!r.center.allFinite()) return make_error("q_opt: entries must be finite");
  if (r.kind == RegionKind::Ball && !(r.epsilon >= 0.0 && std::isfinite(r.epsilon)))
    return make_error("epsilon: must be finite and >= 0");
  return {};
}

ModelParameters region_parameters(const Region& r) {
  ModelParameters p;
  if (r.kind != RegionKind::Box) p.push_back({"q_opt", to_std_vector(r.center)});
  if (r.kind == RegionKind::Ball) p.push_back({"epsilon", r.epsilon});
  if (r.kind == RegionKind::Box) {
    p.push_back({"box_lower", to_std_vector(r.lower)});
    p.push_back({"box_upper", to_std_vector(r.upper)});
  }
  return p;
}

Result<Region> region_from_parameters(const ModelParameters& p, RegionKind kind, int dim) {
  auto joints = [&](const char* name) -> Result<JointVector> {
    Result<std::vector<double>> v = parameter_numbers(p, name);
    if (!v) return make_error(v.error());
    if (v->size() != static_cast<std::size_t>(dim))
      return make_error("attribute '" + std::string(name) + "' has " + std::to_string(v->size()) +
                        " entries, the field has " + std::to_string(dim) + " joints");
    return to_joint_vector(*v);
  };
  if (kind == RegionKind::Box) {
    Result<JointVector> lo = joints("box_lower"), hi = joints("box_upper");
    if (!lo) return make_error(lo.error());
    if (!hi) return make_error(hi.error());
    return Region::box(lo.value(), hi.value());
  }
  Result<JointVector> c = joints("q_opt");
  if (!c) return make_error(c.error());
  if (kind == RegionKind::Point) return Region::point(c.value());
  if (kind == RegionKind::LevelSet) {
    Region r = Region::point(c.value());
    r.kind = RegionKind::LevelSet;
    return r;
  }
  Result<std::vector<double>> eps = parameter_numbers(p, "epsilon");
  if (!eps) return make_error(eps.error());
  if (eps->size() != 1) return make_error("attribute 'epsilon' must be one number");
  return Region::ball(c.value(), eps->front());
}

}  // namespace csef::fields
