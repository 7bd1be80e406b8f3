// Kinematic models against independent references: closed-form positions in named
// postures, the convention of docs/conventions.md section 2, and the analytic Jacobians against
// central finite differences of fk.
#include <catch2/catch.hpp>

#include <numbers>
#include <random>

#include "csef/fields/models/planar2/planar_arm2.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/fields/numbers.hpp"

using namespace csef::fields;
using csef::fields::kPi;

TEST_CASE("planar arm: closed-form postures and Jacobian") {
  PlanarArm2 arm;
  CHECK((arm.fk({0, 0}) - Eigen::Vector2d(1.8, 0)).norm() < 1e-15);
  CHECK((arm.fk({kPi / 2, 0}) - Eigen::Vector2d(0, 1.8)).norm() < 1e-15);
  CHECK((arm.fk({0, kPi}) - Eigen::Vector2d(0.2, 0)).norm() < 1e-15);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int k = 0; k < 200; ++k) {
    Eigen::Vector2d q(u(rng), u(rng));
    Eigen::Matrix2d fd;
    const double h = 1e-6;
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e[i] = h;
      fd.col(i) = (arm.fk(q + e) - arm.fk(q - e)) / (2 * h);
    }
    REQUIRE((arm.jacobian(q) - fd).cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("upper limb: the canonical convention of docs/conventions.md section 2") {
  const ArmSegments seg{0.3, 0.35};
  UpperLimb4 right(seg, Side::Right), left(seg, Side::Left);
  // q = 0: upper arm down, elbow at 90 degrees, forearm forward.
  CHECK((right.elbow(UpperLimb4::Joints::Zero()) - Eigen::Vector3d(0, 0, -0.3)).norm() < 1e-15);
  CHECK((right.fk(UpperLimb4::Joints::Zero()) - Eigen::Vector3d(0.35, 0, -0.3)).norm() < 1e-15);
  // Abduction swings the right arm out to the right (-y), the left arm to +y.
  const UpperLimb4::Joints abd(kPi / 2, 0, 0, 0);
  CHECK((right.elbow(abd) - Eigen::Vector3d(0, -0.3, 0)).norm() < 1e-12);
  CHECK((left.elbow(abd) - Eigen::Vector3d(0, 0.3, 0)).norm() < 1e-12);
  // Flexion swings the arm forward (+x).
  CHECK((right.elbow({0, kPi / 2, 0, 0}) - Eigen::Vector3d(0.3, 0, 0)).norm() < 1e-12);
  // Internal rotation swings the forearm toward the body (+y for the right arm).
  CHECK((right.fk({0, 0, kPi / 2, 0}) - Eigen::Vector3d(0, 0.35, -0.3)).norm() < 1e-12);
  CHECK((left.fk({0, 0, kPi / 2, 0}) - Eigen::Vector3d(0, -0.35, -0.3)).norm() < 1e-12);
  // Full extension (q4 = -pi/2): the forearm continues the upper arm.
  CHECK((right.fk({0, 0, 0, -kPi / 2}) - Eigen::Vector3d(0, 0, -0.65)).norm() < 1e-12);
  // Winter's fractions.
  const ArmSegments w = ArmSegments::from_height(1.75);
  CHECK(w.upper_arm == Approx(0.3255));
  CHECK(w.forearm == Approx(0.35));
}

TEST_CASE("upper limb: analytic Jacobian against finite differences, both arms") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (Side side : {Side::Right, Side::Left}) {
    UpperLimb4 arm(ArmSegments::from_height(1.62), side);
    for (int k = 0; k < 300; ++k) {
      UpperLimb4::Joints q(u(rng), u(rng), u(rng), u(rng));
      Eigen::Matrix<double, 3, 4> fd;
      const double h = 1e-6;
      for (int i = 0; i < 4; ++i) {
        UpperLimb4::Joints e = UpperLimb4::Joints::Zero();
        e[i] = h;
        fd.col(i) = (arm.fk(q + e) - arm.fk(q - e)) / (2 * h);
      }
      REQUIRE((arm.jacobian(q) - fd).cwiseAbs().maxCoeff() < 1e-8);
      // Segment lengths are preserved by every posture.
      REQUIRE(arm.elbow(q).norm() == Approx(arm.segments().upper_arm).epsilon(1e-12));
    }
  }
}
