// Panda forward kinematics from Franka's modified (Craig) DH table (docs/robot.md, "Panda
// kinematics"): frame_i = frame_{i-1} RotX(alpha_i) TransX(a_i) RotZ(q_i) TransZ(d_i), the
// table in panda_dh.hpp.
#include "csef/robot/panda_kinematics.hpp"

#include <array>
#include <cmath>

namespace csef::robot {
namespace {

Eigen::Isometry3d craig(const PandaDhRow& r, double theta) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(r.alpha, Eigen::Vector3d::UnitX()));
  T.translate(Eigen::Vector3d(r.a, 0.0, 0.0));
  T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0.0, 0.0, r.d));
  return T;
}

/// Joint frames 1..7 (the joint axis is each frame's z), flange last.
std::array<Eigen::Isometry3d, 8> frames(const Vector7d& q) noexcept {
  std::array<Eigen::Isometry3d, 8> f;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    T = T * craig(kPandaDh[static_cast<std::size_t>(i)], q[i]);
    f[static_cast<std::size_t>(i)] = T;
  }
  f[7] = T * Eigen::Translation3d(0.0, 0.0, kPandaFlangeOffset);
  return f;
}

}  // namespace

Eigen::Isometry3d panda_flange(const Vector7d& q) noexcept { return frames(q)[7]; }

Eigen::Isometry3d panda_forward(const Vector7d& q, const Eigen::Isometry3d& F_T_EE) noexcept {
  return panda_flange(q) * F_T_EE;
}

Eigen::Isometry3d panda_hand_transform() noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.0, 0.0, kPandaHandTcpOffset));
  T.rotate(Eigen::AngleAxisd(kPandaHandTcpYaw, Eigen::Vector3d::UnitZ()));
  return T;
}

Jacobian panda_zero_jacobian(const Vector7d& q, const Eigen::Isometry3d& F_T_EE) noexcept {
  const auto f = frames(q);
  const Eigen::Vector3d p = (f[7] * F_T_EE).translation();
  Jacobian J;
  for (int i = 0; i < 7; ++i) {
    const Eigen::Isometry3d& Ti = f[static_cast<std::size_t>(i)];
    const Eigen::Vector3d z = Ti.linear().col(2);
    J.block<3, 1>(0, i) = z.cross(p - Ti.translation());
    J.block<3, 1>(3, i) = z;
  }
  return J;
}

}  // namespace csef::robot
