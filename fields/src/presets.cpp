#include "csef/fields/presets.hpp"

#include <numbers>

namespace csef::fields {

CsefDefinition paper_planar2_csef() {
  JointVector q_opt(2);
  q_opt << std::numbers::pi / 4.0, -std::numbers::pi / 3.0;
  CsefDefinition f;
  f.region = Region::ball(q_opt, 0.5);
  f.weights = JointVector::Ones(2);
  return f;
}

CsefDefinition paper_upper_limb4_csef() {
  JointVector q_opt(4);
  q_opt << 0.0, 0.0, 0.0, std::numbers::pi / 6.0;
  JointVector w(4);
  w << 1.0, 1.0, 1.0, 2.0;
  CsefDefinition f;
  f.region = Region::point(q_opt);
  f.weights = w;
  return f;
}

}  // namespace csef::fields
