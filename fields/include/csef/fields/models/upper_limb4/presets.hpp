// The paper's fields for the 4-DoF upper limb (section V-B).
#pragma once

#include "csef/fields/csef.hpp"
#include "csef/fields/tsef.hpp"

namespace csef::fields {

/// 4-DoF upper limb: Point q_opt = (0, 0, 0, pi/6), w = (1, 1, 1, 2) (REBA risk levels).
CsefDefinition paper_upper_limb4_csef();

/// 4-DoF upper limb of a 1.75 m subject (L1 = 0.3255 m, L2 = 0.35 m), paper limits, with
/// paper_upper_limb4_csef(), p0 = 0.
TsefDefinition paper_upper_limb4_tsef(Side side = Side::Right);

}  // namespace csef::fields
