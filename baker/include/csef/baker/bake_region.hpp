// bake_level_region: the CSEF of a region given by a score, Omega = {q : level(q) <= 0}
// (level = score - tau), for a whole grid: the level sampled at every node (OpenMP), then
// the exact weighted distance to the sampled region, inside nodes and edge crossings
// (distance_transform_region.hpp). Used for regions that come from an assessor (RULA).
#pragma once

#include <functional>

#include "csef/baker/bake_csef.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/fields/joint_vector.hpp"

namespace csef::baker {

/// level(q) for q in rad; must be thread-safe and finite (NaN is reported as an error).
using LevelFunction = std::function<double(const fields::JointVector& q)>;

struct RegionBakeStats {
  double sampling_seconds = 0.0;   ///< wall time sampling the level
  double transform_seconds = 0.0;  ///< wall time of the distance transform
};

/// Samples `level` at every node, then f_e = weighted distance to {level <= 0} (0 inside, or
/// minus the distance to the boundary inside when `signed_inside`). With
/// options.store_gradient, the node gradient is the central difference of the baked values
/// (one-sided at the grid border): the transform has no closed-form gradient. Errors: the
/// memory bound, a non-finite level (naming the node), an empty region, and those of
/// region_distance_field. Deterministic for any thread count.
Result<BakedField> bake_level_region(const LevelFunction& level, const fields::JointVector& weights,
                                     bool signed_inside, const GridSpec& grid,
                                     const BakeOptions& options, RegionBakeStats* stats = nullptr);

/// Central-difference node gradients of `values` on `grid` (one-sided at borders), D per node.
std::vector<float> node_gradients(const GridSpec& grid, const std::vector<float>& values);

}  // namespace csef::baker
