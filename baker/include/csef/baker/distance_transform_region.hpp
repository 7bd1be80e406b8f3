// The CSEF of an ergonomic region given by a sampled score (paper eq. (4)):
//   Omega = {q : score(q) <= tau},  f_e(q) = min over q' in Omega of ||W (q - q')||,
// for every node of a grid at once, as the exact weighted distance to a point set that
// samples Omega: its inside nodes and the boundary crossings located between nodes along
// the grid edges. Set, proof and bounds: docs/distance_transform.md, section 2.
#pragma once

#include <vector>

#include "csef/baker/grid_spec.hpp"
#include "csef/fields/joint_vector.hpp"
#include "csef/runtime/result.hpp"

namespace csef::baker {

/// The weighted distance from every node to the sampled region S, in weighted units
/// (weighted rad for joint axes: ||W (q - q')|| with W = diag(weights)), one float per node
/// in GridSpec order:
///   S = {nodes with level <= 0} u B,  B = the points where the linear interpolant of level
///   along a grid edge between an inside and an outside node is 0 (one per such edge).
/// f(x) = min over s in S of ||W (x - s)||, exact up to rounding (squared distances in
/// double, one square root, then float). Hence, at every pair of nodes x, y:
///   |f(x) - f(y)| <= ||W (x - y)||   (1-Lipschitz in the weighted metric, paper eq. (4)),
///   f(x) <= the weighted distance from x to the nearest inside node,
/// up to float rounding (2^-24 relative per value).
///
/// level: score - tau at every node (any unit, <= 0 inside Omega), finite; only its sign
/// and its linear interpolation along edges are used.
/// weights: w_i > 0 per axis, dimensionless per axis unit (the CSEF's W).
/// signed_inside: false gives 0 at the nodes inside Omega (the distance to S); true gives
/// minus the distance to S' = {level > 0} u B there (outside, both modes agree exactly);
/// the signed field is 1-Lipschitz among the nodes of one side and sqrt(2)-Lipschitz across
/// the boundary (docs/distance_transform.md).
///
/// Method: one separable Felzenszwalb-Huttenlocher transform per axis k, whose first pass
/// (along k) has the crossings on axis-k edges as sub-cell parabola vertices; the minimum
/// over k is the squared distance to B, which equals the distance to S outside Omega.
/// Against the continuous region (f* its weighted distance), every crossing lies on an
/// edge with an inside node, so f >= f* - eps_c with eps_c <= max_i w_i h_i, and
/// f <= f* + sigma with sigma the covering radius of the boundary by S (<= delta / sqrt 2
/// + eps_c where the boundary is flat on the scale of a cell, delta the weighted cell
/// diagonal). Deterministic: bit-identical for any `threads` (<= 0: all cores).
///
/// Errors (one line): bad grid, level.size() not the node count, weights.size() not the
/// dimension, a weight not finite and > 0, a non-finite level, no node inside Omega, and in
/// signed mode no node outside Omega (then there is no boundary on the grid).
Result<std::vector<float>> region_distance_field(const GridSpec& grid,
                                                 const std::vector<double>& level,
                                                 const fields::JointVector& weights,
                                                 bool signed_inside, int threads);

}  // namespace csef::baker
