// The Lipschitz check of a baked distance field: a weighted distance to any set is
// 1-Lipschitz in the weighted metric (paper eq. (4)), so every pair of grid nodes x, y must
// satisfy |f(x) - f(y)| <= ||W (x - y)||. A pit or a step that breaks it traps a gradient
// planner, and the error bound of an interpolated field (docs/baker.md) rests on it.
#pragma once

#include <cstdint>
#include <vector>

#include "csef/runtime/axis.hpp"

namespace csef::verify {

struct LipschitzReport {
  std::uint64_t pairs = 0;       ///< node pairs checked
  std::uint64_t violations = 0;  ///< pairs over the bound (beyond float rounding)
  double max_excess =
      0.0;  ///< max of |f(x) - f(y)| - L ||W (x - y)|| (weighted rad), <= 0 when none
  std::uint64_t worst_a = 0;  ///< the node pair of max_excess (GridSpec order)
  std::uint64_t worst_b = 0;
  double worst_distance = 0.0;  ///< ||W (x - y)|| of that pair (weighted rad)
};

/// Checks every pair of nodes within `reach` cells of each other on every axis (offsets in
/// {-reach..reach}^D, each unordered pair once): |f(x) - f(y)| <= L ||W (x - y)|| + slack,
/// slack = 6e-8 (|f(x)| + |f(y)|) + 2 value_error: the float32 rounding of the two stored
/// values (2^-24 relative each) plus a margin for the double arithmetic that computed them,
/// and, for a lossy file, its bound on |stored - baked| for each of the two (weighted rad;
/// 0 for a lossless file).
/// L = 1, except for pairs of a signed field on opposite sides (f(x) < 0 < f(y)), where
/// L = sqrt 2: the signed distance to a sampled boundary is 1-Lipschitz on each side and
/// sqrt(2)-Lipschitz across it (docs/distance_transform.md).
/// axes: the grid (units of the axes, e.g. rad); values: one per node, row-major, axis 0
/// slowest; weights: w_i > 0 per axis (the CSEF's W, dimensionless per axis unit).
/// Preconditions (checked by the caller): values.size() is the node count, weights.size()
/// the dimension, 1 <= reach.
LipschitzReport check_lipschitz(const std::vector<runtime::Axis>& axes,
                                const std::vector<float>& values,
                                const std::vector<double>& weights, int reach, bool signed_field,
                                int threads, double value_error = 0.0);

}  // namespace csef::verify
