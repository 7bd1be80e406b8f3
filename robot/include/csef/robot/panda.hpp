// The Franka Emika Panda's fixed facts the controller needs: its joint count, the fixed-size
// Eigen types of its state, and its joint, torque and torque-rate limits as Franka's
// documentation states them (docs/robot.md, "Panda limits").
#pragma once

#include <array>

#include <Eigen/Core>

namespace csef::robot {

inline constexpr int kPandaDof = 7;

using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
/// The zero Jacobian: base frame, rows [v; w] (m/s and rad/s per rad/s of each joint).
using Jacobian = Eigen::Matrix<double, 6, 7>;

/// Joint torque limits (Nm): 87 on joints 1-4, 12 on joints 5-7.
inline constexpr std::array<double, 7> kPandaTauMax = {87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0};
/// Joint torque-rate limit (Nm/s), every joint.
inline constexpr double kPandaTauRateMax = 1000.0;
/// Joint position limits (rad).
inline constexpr std::array<double, 7> kPandaQMin = {-2.8973, -1.7628, -2.8973, -3.0718,
                                                     -2.8973, -0.0175, -2.8973};
inline constexpr std::array<double, 7> kPandaQMax = {2.8973, 1.7628, 2.8973, -0.0698,
                                                     2.8973, 3.7525, 2.8973};
/// Joint velocity limits (rad/s).
inline constexpr std::array<double, 7> kPandaDqMax = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
/// The control period of the Panda's torque interface (s): 1 kHz.
inline constexpr double kPandaControlPeriod = 0.001;

/// One of the arrays above as an Eigen vector.
inline Vector7d to_vector7(const std::array<double, 7>& a) noexcept {
  return Eigen::Map<const Vector7d>(a.data());
}

}  // namespace csef::robot
