// The person a model is built for: anthropometry (segment lengths from body height by
// Winter's fractions, or measured), the arm, and per-subject joint limits. Every registered
// kinematic model is built from a Subject (model_registry.hpp); a model that is not sized by
// the subject (the planar arm of the paper) ignores the segment lengths.
#pragma once

#include <optional>
#include <string>

#include "csef/fields/anthropometry.hpp"
#include "csef/fields/joint_vector.hpp"
#include "csef/fields/side.hpp"

namespace csef::fields {

/// Segment lengths of a subject (m).
struct ArmSegments {
  double upper_arm = 0.0;  ///< shoulder to elbow, L1
  double forearm = 0.0;    ///< elbow to grasp point (forearm + half hand), L2

  /// Winter's anthropometric fractions of body height H (m): L1 = 0.186 H,
  /// L2 = 0.146 H + 0.054 H (grasp point at mid-hand); anthropometry.hpp.
  static ArmSegments from_height(double height_m) noexcept {
    return {anthropometry::kUpperArm.length * height_m, anthropometry::kGraspLength * height_m};
  }
};

struct Subject {
  std::string name = "default";
  double height = 1.75;             ///< m; segment lengths from Winter's fractions
  std::optional<double> upper_arm;  ///< m, overrides the height-based L1
  std::optional<double> forearm;    ///< m, overrides the height-based L2 (to mid-hand)
  Side side = Side::Right;
  std::optional<JointVector> lower;  ///< rad, per-subject joint limits (the model's dof entries)
  std::optional<JointVector> upper;  ///< rad

  /// The segment lengths (m): from the height, with the measured ones overriding.
  ArmSegments segments() const noexcept {
    ArmSegments s = ArmSegments::from_height(height);
    if (upper_arm) s.upper_arm = *upper_arm;
    if (forearm) s.forearm = *forearm;
    return s;
  }
};

}  // namespace csef::fields
