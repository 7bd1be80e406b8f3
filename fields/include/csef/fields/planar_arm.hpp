// The paper's planar 2-DoF arm (section V-A): two revolute joints, links l1 and l2.
#pragma once

#include <Eigen/Core>

#include "csef/fields/model_info.hpp"

namespace csef::fields {

class PlanarArm2 {
 public:
  /// l1, l2 in m (> 0); the paper uses 1.0 and 0.8. Joint limits [-pi, pi]^2.
  explicit PlanarArm2(double l1 = 1.0, double l2 = 0.8);

  /// End point (m) in the shoulder frame for q (rad): (l1 c1 + l2 c12, l1 s1 + l2 s12).
  Eigen::Vector2d fk(const Eigen::Vector2d& q) const noexcept;
  /// d fk / d q (m/rad), analytic.
  Eigen::Matrix2d jacobian(const Eigen::Vector2d& q) const noexcept;

  double l1() const noexcept { return l1_; }
  double l2() const noexcept { return l2_; }
  const ModelInfo& info() const noexcept { return info_; }

 private:
  double l1_;
  double l2_;
  ModelInfo info_;
};

}  // namespace csef::fields
