// The bimanual object frame of the CSEF paper's section IV-C (object_frame.hpp).
#include "csef/robot/object_frame.hpp"

namespace csef::robot {

Result<ObjectFrameReference> ObjectFrameReference::create(const Eigen::Vector3d& wrist_left,
                                                          const Eigen::Vector3d& wrist_right,
                                                          const Eigen::Isometry3d& ee_left,
                                                          const Eigen::Isometry3d& ee_right) {
  if (!wrist_left.allFinite() || !wrist_right.allFinite() || !ee_left.matrix().allFinite() ||
      !ee_right.matrix().allFinite()) {
    return make_error("object frame: the wrist positions and end-effector poses must be finite");
  }
  const Eigen::Vector3d d = wrist_right - wrist_left;
  if (d.norm() < 1e-3) return make_error("object frame: the wrists are closer than 1 mm");
  const Eigen::Vector3d w0 = 0.5 * (wrist_left + wrist_right);
  const Eigen::Vector3d y = d.normalized();
  const Eigen::Vector3d a = ee_left.translation() - w0, b = ee_right.translation() - w0;
  const Eigen::Vector3d n = a.cross(b);
  // X lies in the plane (orthogonal to n) and is orthogonal to Y: along n x Y.
  Eigen::Vector3d x = n.cross(y);
  const double scale = a.norm() * b.norm();
  if (!(scale > 1e-12) || !(x.norm() > 1e-6 * scale)) {
    return make_error(
        "object frame: the plane through the wrists' midpoint and the two end effectors is "
        "degenerate (collinear points, or its normal along the wrist axis)");
  }
  x.normalize();
  if (x.dot(a + b) < 0.0) x = -x;  // toward the end effectors
  ObjectFrameReference r;
  r.w0_.linear().col(0) = x;
  r.w0_.linear().col(1) = y;
  r.w0_.linear().col(2) = x.cross(y);
  r.w0_.translation() = w0;
  r.y0_ = y;
  r.v_l_ = a;
  r.v_r_ = b;
  r.r_l0_ = Eigen::Quaterniond(ee_left.linear()).normalized();
  r.r_r0_ = Eigen::Quaterniond(ee_right.linear()).normalized();
  r.last_.left = CartesianPose::from_transform(ee_left);
  r.last_.right = CartesianPose::from_transform(ee_right);
  r.last_.object = r.w0_;
  r.last_.ok = true;
  return r;
}

ObjectFrameReference::Pair ObjectFrameReference::reference(
    const Eigen::Vector3d& wrist_left, const Eigen::Vector3d& wrist_right) noexcept {
  const Eigen::Vector3d d = wrist_right - wrist_left;
  if (!wrist_left.allFinite() || !wrist_right.allFinite() || !(d.norm() >= 1e-3)) {
    Pair p = last_;
    p.ok = false;
    return p;
  }
  const Eigen::Vector3d wt = 0.5 * (wrist_left + wrist_right);
  // R_0^T: the smallest rotation taking the initial wrist axis to the current one.
  const Eigen::Quaterniond r0t = Eigen::Quaterniond::FromTwoVectors(y0_, d.normalized());
  Pair p;
  p.left.position = wt + r0t * v_l_;
  p.right.position = wt + r0t * v_r_;
  p.left.orientation = (r0t * r_l0_).normalized();
  p.right.orientation = (r0t * r_r0_).normalized();
  p.object = Eigen::Isometry3d::Identity();
  p.object.linear() = r0t.toRotationMatrix() * w0_.linear();
  p.object.translation() = wt;
  p.ok = true;
  last_ = p;
  return p;
}

}  // namespace csef::robot
