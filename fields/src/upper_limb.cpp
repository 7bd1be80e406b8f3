#include "csef/fields/upper_limb.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace csef::fields {
namespace {

constexpr double kPi = std::numbers::pi;

// The left arm is the sagittal mirror image: negate every y component.
Eigen::Vector3d mirror_if_left(Side side, Eigen::Vector3d v) noexcept {
  if (side == Side::Left) v.y() = -v.y();
  return v;
}

// Elbow flexion from full extension: theta_e = q4 + pi/2 (q4 = 0 is a right angle).
double elbow_flexion(double q4) noexcept { return q4 + kPi / 2.0; }

}  // namespace

UpperLimb4::UpperLimb4(ArmSegments segments, Side side) : segments_(segments), side_(side) {
  info_.name = "upper_limb4";
  info_.dof = 4;
  info_.task_dim = 3;
  info_.joint_names = {"q1", "q2", "q3", "q4"};
  info_.joint_long_names = {"shoulder abduction/adduction", "shoulder flexion/extension",
                            "shoulder internal/external rotation", "elbow flexion/extension"};
  info_.lower = JointVector(4);
  info_.upper = JointVector(4);
  info_.lower << -kPi / 18.0, -kPi / 3.0, -kPi / 3.0, -kPi / 2.0;
  info_.upper << 17.0 * kPi / 18.0, 17.0 * kPi / 18.0, kPi / 2.0, kPi / 3.0;
}

void UpperLimb4::set_limits(const Joints& lower, const Joints& upper) {
  info_.lower = lower;
  info_.upper = upper;
}

Eigen::Matrix3d UpperLimb4::shoulder_rotation(const Joints& q) noexcept {
  using Eigen::AngleAxisd;
  return (AngleAxisd(-q[0], Eigen::Vector3d::UnitX()) *
          AngleAxisd(-q[1], Eigen::Vector3d::UnitY()) * AngleAxisd(q[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Vector3d UpperLimb4::elbow(const Joints& q) const noexcept {
  return mirror_if_left(side_, shoulder_rotation(q) * Eigen::Vector3d(0, 0, -segments_.upper_arm));
}

Eigen::Vector3d UpperLimb4::fk(const Joints& q) const noexcept {
  const double th = elbow_flexion(q[3]);
  const Eigen::Vector3d local(segments_.forearm * std::sin(th), 0.0,
                              -segments_.upper_arm - segments_.forearm * std::cos(th));
  return mirror_if_left(side_, shoulder_rotation(q) * local);
}

Eigen::Matrix<double, 3, 4> UpperLimb4::jacobian(const Joints& q) const noexcept {
  // With h = R_x(-q1) R_y(-q2) R_z(q3) v(q4) and dR_a(t)/dt = [a]x R_a(t):
  //   dh/dq1 = -e_x x h,  dh/dq2 = -(R_x(-q1) e_y) x h,  dh/dq3 = (R_x(-q1) R_y(-q2) e_z) x h,
  //   dh/dq4 = R_s dv/dq4.
  using Eigen::AngleAxisd;
  const Eigen::Matrix3d rx = AngleAxisd(-q[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d rxy = rx * AngleAxisd(-q[1], Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d rs = rxy * AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double th = elbow_flexion(q[3]);
  const Eigen::Vector3d local(segments_.forearm * std::sin(th), 0.0,
                              -segments_.upper_arm - segments_.forearm * std::cos(th));
  const Eigen::Vector3d h = rs * local;
  Eigen::Matrix<double, 3, 4> j;
  j.col(0) = -Eigen::Vector3d::UnitX().cross(h);
  j.col(1) = -(rx * Eigen::Vector3d::UnitY()).cross(h);
  j.col(2) = (rxy * Eigen::Vector3d::UnitZ()).cross(h);
  j.col(3) = rs * Eigen::Vector3d(segments_.forearm * std::cos(th), 0.0,
                                  segments_.forearm * std::sin(th));
  if (side_ == Side::Left) j.row(1) = -j.row(1);
  return j;
}

}  // namespace csef::fields
