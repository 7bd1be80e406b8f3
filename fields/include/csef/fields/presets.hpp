// The paper's default fields (paper sections V-A and V-B; the values are listed with their
// sources in docs/conventions.md section 1) for every model: each model's folder
// (models/<name>/presets.hpp) holds its own.
#pragma once

#include "csef/fields/models/planar2/presets.hpp"
#include "csef/fields/models/upper_limb4/presets.hpp"
