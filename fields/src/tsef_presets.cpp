#include "csef/fields/tsef_presets.hpp"

#include "csef/fields/presets.hpp"

namespace csef::fields {

TsefDefinition paper_planar2_tsef() {
  TsefDefinition d;
  d.model = PlanarArm2(1.0, 0.8);
  d.field = paper_planar2_csef();
  d.p0 = TaskVector::Zero(2);
  return d;
}

TsefDefinition paper_upper_limb4_tsef(Side side) {
  TsefDefinition d;
  d.model = UpperLimb4(ArmSegments::from_height(1.75), side);
  d.field = paper_upper_limb4_csef();
  d.p0 = TaskVector::Zero(3);
  return d;
}

}  // namespace csef::fields
