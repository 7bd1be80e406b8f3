// The paper's default fields as named presets (paper sections V-A and V-B; the values are
// listed with their sources in docs/conventions.md section 1).
#pragma once

#include "csef/fields/csef.hpp"

namespace csef::fields {

/// 2-DoF planar arm: Ball around q_opt = (pi/4, -pi/3) with epsilon = 0.5, w = (1, 1).
CsefDefinition paper_planar2_csef();

/// 4-DoF upper limb: Point q_opt = (0, 0, 0, pi/6), w = (1, 1, 1, 2) (REBA risk levels).
CsefDefinition paper_upper_limb4_csef();

}  // namespace csef::fields
