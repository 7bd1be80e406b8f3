// The 4-DoF human upper limb in the project's canonical convention (docs/conventions.md,
// upper-limb model): body frame at the shoulder centre, x forward, y left, z up; three shoulder
// joints and the elbow; right arm, or the left arm mirrored in the sagittal plane.
#pragma once

#include <Eigen/Core>

#include "csef/fields/model_info.hpp"

namespace csef::fields {

enum class Side { Right, Left };

/// Segment lengths of a subject (m).
struct ArmSegments {
  double upper_arm = 0.0;  ///< shoulder to elbow, L1
  double forearm = 0.0;    ///< elbow to grasp point (forearm + half hand), L2

  /// Winter's anthropometric fractions of body height H (m): L1 = 0.186 H,
  /// L2 = 0.146 H + 0.054 H (grasp point at mid-hand).
  static ArmSegments from_height(double height_m) noexcept {
    return {0.186 * height_m, 0.200 * height_m};
  }
};

class UpperLimb4 {
 public:
  using Joints = Eigen::Vector4d;

  /// Segment lengths in m (> 0). Joint limits default to the paper's (rad):
  /// q1 [-pi/18, 17pi/18], q2 [-pi/3, 17pi/18], q3 [-pi/3, pi/2], q4 [-pi/2, pi/3].
  explicit UpperLimb4(ArmSegments segments = ArmSegments::from_height(1.75),
                      Side side = Side::Right);

  /// Replaces the joint limits (rad); lower < upper per joint is the caller's duty.
  void set_limits(const Joints& lower, const Joints& upper);

  /// Elbow centre (m) in the shoulder frame.
  Eigen::Vector3d elbow(const Joints& q) const noexcept;
  /// Hand grasp point (m) in the shoulder frame.
  Eigen::Vector3d fk(const Joints& q) const noexcept;
  /// d fk / d q (m/rad), analytic.
  Eigen::Matrix<double, 3, 4> jacobian(const Joints& q) const noexcept;

  /// Shoulder rotation R_s = R_x(-q1) R_y(-q2) R_z(q3) of the right arm (unmirrored).
  static Eigen::Matrix3d shoulder_rotation(const Joints& q) noexcept;

  const ArmSegments& segments() const noexcept { return segments_; }
  Side side() const noexcept { return side_; }
  const ModelInfo& info() const noexcept { return info_; }

 private:
  ArmSegments segments_;
  Side side_;
  ModelInfo info_;
};

}  // namespace csef::fields
