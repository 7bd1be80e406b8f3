// The Panda's kinematic facts: Franka's modified (Craig) DH table, the flange offset and the
// Franka Hand's TCP (docs/robot.md, "Panda kinematics"). The one copy: the closed-form FK
// (panda_kinematics.hpp) and the simulation's KDL chain (csef::sim::PandaModel) both read it.
#pragma once

#include <array>

namespace csef::robot {

/// One row of Franka's modified (Craig) DH table:
/// frame_i = frame_{i-1} RotX(alpha) TransX(a) RotZ(q_i) TransZ(d).
struct PandaDhRow {
  double a;      ///< m
  double d;      ///< m
  double alpha;  ///< rad
};

/// pi / 2 (rad), exactly the double std::numbers::pi / 2.
inline constexpr double kPandaHalfPi = 1.57079632679489661923;

/// Joints 1..7 (Franka's documentation, "Control parameters").
inline constexpr std::array<PandaDhRow, 7> kPandaDh = {{{0.0, 0.333, 0.0},
                                                        {0.0, 0.0, -kPandaHalfPi},
                                                        {0.0, 0.316, kPandaHalfPi},
                                                        {0.0825, 0.0, kPandaHalfPi},
                                                        {-0.0825, 0.384, -kPandaHalfPi},
                                                        {0.0, 0.0, kPandaHalfPi},
                                                        {0.088, 0.0, kPandaHalfPi}}};

/// Flange offset along the frame-7 z axis (m).
inline constexpr double kPandaFlangeOffset = 0.107;
/// The flange as an eighth DH row: frame 7 to the flange, no joint (q = 0).
inline constexpr PandaDhRow kPandaFlangeDh = {0.0, kPandaFlangeOffset, 0.0};

/// Franka Hand TCP offset along the flange z axis (m); its frame is also turned
/// kPandaHandTcpYaw about z.
inline constexpr double kPandaHandTcpOffset = 0.1034;
/// The Franka Hand TCP's rotation about the flange z axis (rad): -pi/4.
inline constexpr double kPandaHandTcpYaw = -kPandaHalfPi / 2.0;

}  // namespace csef::robot
