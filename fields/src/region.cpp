#include "csef/fields/region.hpp"

namespace csef::fields {

std::string_view to_string(RegionKind kind) noexcept {
  switch (kind) {
    case RegionKind::Point: return "point";
    case RegionKind::Ball: return "ball";
    case RegionKind::Box: return "box";
  }
  return "unknown";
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

}  // namespace csef::fields
