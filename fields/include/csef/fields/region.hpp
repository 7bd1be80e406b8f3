// Ergonomic regions Omega (paper eq. (4)) and the weighted distance to them. The metric is
// ||W (q - q')|| with W = diag(w), w > 0: in scaled coordinates u = W q every region below
// becomes a Euclidean point, ball or box, which is why closest points have closed forms.
#pragma once

#include <string_view>

#include "csef/fields/joint_vector.hpp"

namespace csef::fields {

enum class RegionKind {
  Point,  ///< Omega = {q_opt}
  Ball,   ///< Omega = {q : ||W (q - q_opt)|| <= epsilon}
  Box,    ///< Omega = {q : lower <= q <= upper}, axis-aligned
};

/// "point", "ball", "box".
std::string_view to_string(RegionKind kind) noexcept;

struct Region {
  RegionKind kind = RegionKind::Point;
  JointVector center;   ///< q_opt (rad), Point and Ball
  double epsilon = 0.0; ///< Ball radius in the weighted metric (rad), >= 0
  JointVector lower;    ///< Box lower corner (rad)
  JointVector upper;    ///< Box upper corner (rad), >= lower

  static Region point(const JointVector& q_opt);
  static Region ball(const JointVector& q_opt, double epsilon);
  static Region box(const JointVector& lower, const JointVector& upper);

  /// Joint-space dimension of the region.
  int dim() const noexcept;
};

}  // namespace csef::fields
