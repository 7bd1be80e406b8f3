// The paper's TSEFs (its CSEFs over its models, p0 = 0): declared with each model's CSEF
// preset in models/<name>/presets.hpp.
#pragma once

#include "csef/fields/presets.hpp"
