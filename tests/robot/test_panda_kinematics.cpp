// The closed-form Panda kinematics against Franka's documented flange position at q = 0 and
// against central differences of its own forward kinematics.
#include <random>

#include <catch2/catch.hpp>

#include "csef/robot/panda_kinematics.hpp"
#include "robot_test_util.hpp"

using namespace csef;
using robot::Vector7d;

TEST_CASE("panda kinematics: the flange at q = 0 is at (0.088, 0, 0.926) m") {
  const Eigen::Isometry3d T = robot::panda_flange(Vector7d::Zero());
  CHECK((T.translation() - Eigen::Vector3d(0.088, 0.0, 0.926)).norm() < 1e-12);
  // At q = 0 the flange z axis points down (the last alpha = pi/2 turns it) and x along base x.
  CHECK((T.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  CHECK((T.linear().col(0) - Eigen::Vector3d(1, 0, 0)).norm() < 1e-12);
  // The hand TCP is 0.1034 m further down.
  const Eigen::Isometry3d E = robot::panda_forward(Vector7d::Zero(), robot::panda_hand_transform());
  CHECK((E.translation() - Eigen::Vector3d(0.088, 0.0, 0.926 - 0.1034)).norm() < 1e-12);
}

TEST_CASE("panda kinematics: zero Jacobian equals central differences of FK") {
  std::mt19937_64 rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Vector7d q = test::random_posture(rng);
    const Eigen::Isometry3d F =
        trial % 2 ? robot::panda_hand_transform() : Eigen::Isometry3d::Identity();
    const robot::Jacobian J = robot::panda_zero_jacobian(q, F);
    for (int i = 0; i < 7; ++i) {
      Vector7d qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Tp = robot::panda_forward(qp, F), Tm = robot::panda_forward(qm, F);
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      // Angular velocity: R(q+h) R(q-h)^T = exp([w] 2h).
      const Eigen::AngleAxisd aa(Tp.linear() * Tm.linear().transpose());
      const Eigen::Vector3d w = aa.axis() * aa.angle() / (2 * h);
      // Central differences: truncation O(h^2) ~ 1e-12, roundoff ~ 1e-16 / h = 1e-10.
      CHECK((J.block<3, 1>(0, i) - v).norm() < 1e-8);
      CHECK((J.block<3, 1>(3, i) - w).norm() < 1e-8);
    }
  }
}
