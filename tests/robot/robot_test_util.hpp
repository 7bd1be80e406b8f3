// Test helpers: Panda states from the closed-form kinematics, random SPD "mass" matrices
// (only the algebra matters where they are used: no rigid-body dynamics here) and random
// postures within the joint limits.
#pragma once

#include <random>

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "csef/robot/cartesian_impedance.hpp"
#include "csef/robot/panda.hpp"
#include "csef/robot/panda_kinematics.hpp"
#include "csef/robot/panda_state.hpp"

namespace csef::test {

/// A controller with options o; the test fails if create() rejects them.
inline robot::CartesianImpedanceController make_controller(const robot::ImpedanceOptions& o) {
  auto c = robot::CartesianImpedanceController::create(o);
  REQUIRE(c.ok());
  return std::move(*c);
}

/// The state of the Panda (Franka Hand TCP) at q, dq; no mass matrix.
inline robot::PandaState panda_state(const robot::Vector7d& q,
                                     const robot::Vector7d& dq = robot::Vector7d::Zero()) {
  robot::PandaState s;
  s.q = q;
  s.dq = dq;
  s.O_T_EE = robot::panda_forward(q, robot::panda_hand_transform());
  s.zero_jacobian = robot::panda_zero_jacobian(q, robot::panda_hand_transform());
  return s;
}

/// Franka's "ready" posture (rad), away from singularities and limits.
inline robot::Vector7d ready_posture() {
  robot::Vector7d q;
  q << 0.0, -0.785398163, 0.0, -2.35619449, 0.0, 1.57079633, 0.785398163;
  return q;
}

/// Uniform in [lo + margin, hi - margin] per joint (rad).
inline robot::Vector7d random_posture(std::mt19937_64& rng, double margin = 0.1) {
  const robot::Vector7d lo = robot::to_vector7(robot::kPandaQMin);
  const robot::Vector7d hi = robot::to_vector7(robot::kPandaQMax);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  robot::Vector7d q;
  for (int i = 0; i < 7; ++i) q[i] = lo[i] + margin + (hi[i] - lo[i] - 2 * margin) * u(rng);
  return q;
}

/// A random symmetric positive definite matrix with eigenvalues in [lo, hi] (kg m^2).
inline robot::Matrix7d random_spd(std::mt19937_64& rng, double lo = 0.05, double hi = 3.0) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(lo, hi);
  robot::Matrix7d G;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) G(i, j) = n(rng);
  const Eigen::HouseholderQR<robot::Matrix7d> qr(G);
  const robot::Matrix7d Q = qr.householderQ();
  robot::Vector7d ev;
  for (int i = 0; i < 7; ++i) ev[i] = u(rng);
  robot::Matrix7d M = Q * ev.asDiagonal() * Q.transpose();
  return 0.5 * (M + M.transpose());
}

}  // namespace csef::test
