// The paper's TSEFs as named presets: its CSEFs (presets.hpp) over its models, p0 = 0.
#pragma once

#include "csef/fields/tsef.hpp"

namespace csef::fields {

/// Planar 2-DoF arm l1 = 1.0 m, l2 = 0.8 m, with paper_planar2_csef().
TsefDefinition paper_planar2_tsef();

/// 4-DoF upper limb of a 1.75 m subject (L1 = 0.3255 m, L2 = 0.35 m), paper limits, with
/// paper_upper_limb4_csef().
TsefDefinition paper_upper_limb4_tsef(Side side = Side::Right);

}  // namespace csef::fields
