// The paper's fields for the planar 2-DoF arm (section V-A).
#pragma once

#include "csef/fields/csef.hpp"
#include "csef/fields/tsef.hpp"

namespace csef::fields {

/// 2-DoF planar arm: Ball around q_opt = (pi/4, -pi/3) with epsilon = 0.5, w = (1, 1).
CsefDefinition paper_planar2_csef();

/// Planar 2-DoF arm l1 = 1.0 m, l2 = 0.8 m, with paper_planar2_csef(), p0 = 0.
TsefDefinition paper_planar2_tsef();

}  // namespace csef::fields
