// The exact squared weighted Euclidean distance transform of a function sampled on a
// GridSpec (Felzenszwalb and Huttenlocher, Theory of Computing 8, 2012), any dimension
// 1..7: one 1-D lower-envelope-of-parabolas pass per axis, linear in the node count.
// The ergonomic region's CSEF built on top of it is in distance_transform_region.hpp.
#pragma once

#include <vector>

#include "csef/baker/grid_spec.hpp"
#include "csef/runtime/result.hpp"

namespace csef::baker {

/// D(x) = min over grid nodes p of  sum_i (a_i (x_i - p_i))^2 + f(p),  a_i = w_i h_i,
/// at every node x, where x_i, p_i are node indices, h_i the spacing of axis i (axis
/// units) and w_i = axis_weight[i] (> 0, weighted units per axis unit). D is in squared
/// weighted units (weighted rad^2 for joint axes); f is in the same unit.
///
/// f: one value per node in GridSpec order (row-major, axis 0 slowest); +inf marks nodes
/// that are not sources (an indicator mask is f = 0 on the set, +inf elsewhere, and D is
/// then the squared weighted distance to the nearest node of the set). D is +inf only
/// where f is +inf everywhere. Exact up to rounding: every value is one parabola of the
/// brute-force minimum. Deterministic: bit-identical for any `threads` (<= 0: all cores).
///
/// Errors (one line): bad grid (0 or more than 7 axes, invalid axis), f.size() not the
/// node count, axis_weight.size() not the dimension, a weight not finite and > 0, a NaN or
/// -inf in f.
Result<std::vector<double>> squared_distance_transform(const GridSpec& grid, std::vector<double> f,
                                                       const std::vector<double>& axis_weight,
                                                       int threads);

}  // namespace csef::baker
