// Ergonomic regions Omega (paper eq. (4)) and the weighted distance to them: the one type
// for every region kind, with its names, validation and the values a file records, all in
// region.cpp (evaluate() in csef.cpp is the one switch that computes distances).
//
// The metric is ||W (q - q')|| with W = diag(w), w > 0: in scaled coordinates u = W q the
// point, ball and box regions become a Euclidean point, ball or box, which is why their
// closest points have closed forms. Those three are convex, and code relies on it where it
// says so: the maximum of their distance over a box is attained at a vertex (tsef.cpp
// validate, verify's float-rounding term). An assessor's level set {q : level(q) <= 0} is
// not assumed convex (or even connected): it has no closed form, evaluate() answers
// InvalidInput for it, and it is baked by the exact distance transform (baker/bake_region.hpp).
#pragma once

#include <optional>
#include <string_view>

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/model_parameters.hpp"
#include "csef/runtime/result.hpp"

namespace csef::fields {

enum class RegionKind {
  Point,     ///< Omega = {q_opt}
  Ball,      ///< Omega = {q : ||W (q - q_opt)|| <= epsilon}
  Box,       ///< Omega = {q : lower <= q <= upper}, axis-aligned
  LevelSet,  ///< Omega = {q : level(q) <= 0} of an assessor (RULA surrogate - tau); q_opt its
             ///< most ergonomic posture
};

/// "point", "ball", "box", "assessor" (the names of configs and files).
std::string_view to_string(RegionKind kind) noexcept;
/// The kind named `name` (as to_string), or nullopt.
std::optional<RegionKind> region_kind_from_string(std::string_view name) noexcept;
/// True for the kinds with a closed-form distance (point, ball, box): the convex ones.
constexpr bool is_analytic(RegionKind kind) noexcept { return kind != RegionKind::LevelSet; }

struct Region {
  RegionKind kind = RegionKind::Point;
  JointVector center;    ///< q_opt (rad): Point, Ball, LevelSet
  double epsilon = 0.0;  ///< Ball radius in the weighted metric (rad), >= 0
  JointVector lower;     ///< Box lower corner (rad)
  JointVector upper;     ///< Box upper corner (rad), >= lower

  static Region point(const JointVector& q_opt);
  static Region ball(const JointVector& q_opt, double epsilon);
  static Region box(const JointVector& lower, const JointVector& upper);

  /// Joint-space dimension of the region.
  int dim() const noexcept;
};

/// Checks a region of `dim` joints: finite q_opt with dim entries (point, ball, level set),
/// epsilon finite >= 0 (ball), finite lower <= upper with dim entries (box). One line.
Result<void> validate(const Region& region, int dim);

/// What a file records of a region besides its kind: q_opt (point, ball, level set),
/// epsilon (ball), box_lower and box_upper (box), in that order.
ModelParameters region_parameters(const Region& region);

/// The region of kind `kind` with `dim` joints from region_parameters(). Errors name the
/// attribute ("attribute 'q_opt' has 3 entries, the field has 2 joints").
Result<Region> region_from_parameters(const ModelParameters& parameters, RegionKind kind, int dim);

}  // namespace csef::fields
