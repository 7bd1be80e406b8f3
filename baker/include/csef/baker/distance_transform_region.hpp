// The CSEF of an ergonomic region given by a sampled score (paper eq. (4)):
//   Omega = {q : score(q) <= tau},  f_e(q) = min over q' in Omega of ||W (q - q')||,
// for every node of a grid at once, with the boundary of Omega located between nodes
// (sub-cell) rather than snapped to them. Method and error bound: docs/distance_transform.md.
#pragma once

#include <vector>

#include "csef/baker/grid_spec.hpp"
#include "csef/fields/joint_vector.hpp"
#include "csef/runtime/result.hpp"

namespace csef::baker {

/// The weighted distance from every node to Omega = {level <= 0}, in weighted units
/// (weighted rad for joint axes: ||W (q - q')|| with W = diag(weights)), one float per node
/// in GridSpec order.
///
/// level: score - tau at every node (any unit, <= 0 inside Omega), finite. Between nodes
/// the boundary is where the linear interpolant of level along a grid edge changes sign.
/// weights: w_i > 0 per axis, dimensionless per axis unit (the CSEF's W).
/// signed_inside: false gives 0 at the nodes inside Omega; true gives minus the weighted
/// distance to the boundary there (so the value is <= 0 inside, > 0 outside, continuous).
///
/// Method: the exact distance to the set of boundary crossings on the grid edges (one
/// separable Felzenszwalb-Huttenlocher transform per axis, the first pass with the crossings
/// as sub-cell parabola vertices, tracking the nearest crossing), then a first-order
/// correction by the tangent plane of the boundary at that crossing.
/// Error bound, delta = sqrt(sum (w_i h_i)^2) the weighted cell diagonal, f* the true
/// distance: for a boundary of curvature radius >= R > delta (weighted units) and a level
/// that behaves like a distance near it, |f - f*| <= delta^2 / (2 R) at every node; for a
/// piecewise-smooth boundary (edges, corners), |f - f*| <= eps_c + delta min(1, delta / |f*|)
/// with eps_c <= max_i w_i h_i. The argument is in docs/distance_transform.md.
/// Deterministic: bit-identical for any `threads` (<= 0: all cores).
///
/// Errors (one line): bad grid, level.size() not the node count, weights.size() not the
/// dimension, a weight not finite and > 0, a non-finite level, no node inside Omega, and in
/// signed mode no node outside Omega (then there is no boundary on the grid).
Result<std::vector<float>> region_distance_field(const GridSpec& grid,
                                                 const std::vector<double>& level,
                                                 const fields::JointVector& weights,
                                                 bool signed_inside, int threads);

}  // namespace csef::baker
