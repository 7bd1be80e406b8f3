// A field baked in memory straight to the real-time grid, without a file image in between:
// for a program that bakes and then looks up at once (a simulation, a planning session).
// The grid equals formats::to_runtime_grid of the field's file image, value for value.
#pragma once

#include "csef/baker/bake_csef.hpp"
#include "csef/runtime/any_grid.hpp"
#include "csef/runtime/result.hpp"

namespace csef::baker {

/// The runtime grid of `field`: its axes, its values (weighted rad) and, when baked, its
/// gradients (copied; `field` is unchanged). Fails with runtime::AnyGrid::create's one-line
/// error (axes, sizes, finiteness) or, when memory runs out, "cannot build the runtime grid:
/// <what>". Not real-time safe (allocates).
Result<runtime::AnyGrid> to_runtime_grid(const BakedField& field);

}  // namespace csef::baker
