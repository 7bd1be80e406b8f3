// HumanArm against independent references: fields::UpperLimb4's closed-form FK (both
// sides), finite differences of FK and of the potential energy built from the segment
// centres of mass, and energy conservation of the unforced arm.
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "csef/sim/human_arm.hpp"

using csef::sim::HumanArm;
using csef::sim::Vector4;

namespace {

csef::fields::UpperLimb4 limb(csef::fields::Side side) {
  csef::fields::Subject s;
  s.height = 1.62;
  s.side = side;
  auto a = csef::fields::UpperLimb4::from_subject(s);
  REQUIRE(a.ok());
  return a.value();
}

csef::sim::HumanArmOptions options() {
  csef::sim::HumanArmOptions o;
  o.body_mass = 64.0;
  o.world_from_shoulder = Eigen::Isometry3d::Identity();
  o.world_from_shoulder.translate(Eigen::Vector3d(0.9, -0.1, 1.3));
  o.world_from_shoulder.rotate(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ()));
  return o;
}

HumanArm make(csef::fields::Side side) {
  auto h = HumanArm::create(limb(side), options());
  REQUIRE(h.ok());
  return std::move(h.value());
}

Vector4 random_q(std::mt19937& rng, const csef::fields::UpperLimb4& arm) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vector4 q;
  for (int i = 0; i < 4; ++i)
    q(i) = arm.info().lower(i) + u(rng) * (arm.info().upper(i) - arm.info().lower(i));
  return q;
}

}  // namespace

TEST_CASE("Human arm hand equals UpperLimb4 FK in the world, both sides", "[sim][human]") {
  for (auto side : {csef::fields::Side::Right, csef::fields::Side::Left}) {
    const HumanArm h = make(side);
    std::mt19937 rng(1);
    for (int n = 0; n < 100; ++n) {
      const Vector4 q = random_q(rng, h.kinematics());
      const Eigen::Vector3d expected = options().world_from_shoulder * h.kinematics().fk(q);
      CHECK((h.hand_position(q) - expected).norm() < 1e-12);
    }
  }
}

TEST_CASE("Human arm hand Jacobian equals finite differences", "[sim][human]") {
  const HumanArm h = make(csef::fields::Side::Left);
  std::mt19937 rng(2);
  const double d = 1e-6;
  for (int n = 0; n < 50; ++n) {
    const Vector4 q = random_q(rng, h.kinematics());
    const Eigen::Matrix<double, 3, 4> j = h.hand_jacobian(q);
    for (int k = 0; k < 4; ++k) {
      Vector4 qp = q, qm = q;
      qp(k) += d;
      qm(k) -= d;
      CHECK((j.col(k) - (h.hand_position(qp) - h.hand_position(qm)) / (2 * d)).norm() < 1e-8);
    }
  }
}

TEST_CASE("Human arm hand_kinematics equals KDL's FK and Jacobian solvers", "[sim][human]") {
  for (auto side : {csef::fields::Side::Right, csef::fields::Side::Left}) {
    const HumanArm h = make(side);
    std::mt19937 rng(3);
    for (int n = 0; n < 100; ++n) {
      const Vector4 q = random_q(rng, h.kinematics());
      Eigen::Vector3d p;
      Eigen::Matrix<double, 3, 4> j;
      h.hand_kinematics(q, p, j);
      CHECK((p - h.hand_position(q)).norm() < 1e-14);
      CHECK((j - h.hand_jacobian(q)).cwiseAbs().maxCoeff() < 1e-14);
    }
  }
}

TEST_CASE("Human arm gravity is the gradient of the segments' potential energy", "[sim][human]") {
  for (auto side : {csef::fields::Side::Right, csef::fields::Side::Left}) {
    const HumanArm h = make(side);
    std::mt19937 rng(3);
    const double d = 1e-5;
    for (int n = 0; n < 50; ++n) {
      const Vector4 q = random_q(rng, h.kinematics());
      const Vector4 g = h.gravity(q);
      for (int k = 0; k < 4; ++k) {
        Vector4 qp = q, qm = q;
        qp(k) += d;
        qm(k) -= d;
        const double fd = (h.potential_energy(qp) - h.potential_energy(qm)) / (2 * d);
        // V ~ 30 J: rounding ~1e-14 / 1e-5 = 1e-9 Nm; truncation ~1e-10 Nm.
        CHECK(std::abs(g(k) - fd) < 1e-7);
      }
    }
  }
  const auto m = make(csef::fields::Side::Right).segment_masses();
  CHECK(m[0] + m[1] + m[2] == Approx(0.050 * 64.0).epsilon(1e-12));  // Winter: 5.0 % per arm
}

TEST_CASE("Human arm M is SPD and the unforced arm conserves energy", "[sim][human]") {
  const HumanArm h = make(csef::fields::Side::Right);
  std::mt19937 rng(4);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Matrix4d m = h.mass(random_q(rng, h.kinematics()));
    CHECK((m - m.transpose()).norm() < 1e-14);
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(m).eigenvalues().minCoeff() > 0.005);
  }
  Vector4 q(0.3, 0.5, 0.1, 0.2), dq(0.5, -1.0, 0.7, 1.5);
  const Vector4 zero = Vector4::Zero();
  const Eigen::Vector3d no_force = Eigen::Vector3d::Zero();
  auto energy = [&](const Vector4& x, const Vector4& v) {
    return h.kinetic_energy(x, v) + h.potential_energy(x);
  };
  const double e0 = energy(q, dq), dt = 1e-4;
  double drift = 0.0;
  for (int s = 0; s < 10000; ++s) {
    auto f = [&](const Vector4& x, const Vector4& v) {
      return h.acceleration(x, v, zero, no_force);
    };
    const Vector4 a1 = f(q, dq), v1 = dq;
    const Vector4 a2 = f(q + 0.5 * dt * v1, dq + 0.5 * dt * a1), v2 = dq + 0.5 * dt * a1;
    const Vector4 a3 = f(q + 0.5 * dt * v2, dq + 0.5 * dt * a2), v3 = dq + 0.5 * dt * a2;
    const Vector4 a4 = f(q + dt * v3, dq + dt * a3), v4 = dq + dt * a3;
    q += dt / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    dq += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    drift = std::max(drift, std::abs(energy(q, dq) - e0));
  }
  INFO("drift " << drift << " J of E0 = " << e0 << " J");
  CHECK(drift < 1e-7);
}

TEST_CASE("Human arm rejects bad options", "[sim][human]") {
  auto o = options();
  o.body_mass = -1.0;
  const auto h = HumanArm::create(limb(csef::fields::Side::Right), o);
  REQUIRE_FALSE(h.ok());
  CHECK(h.error() == "human arm: body_mass must be a positive number of kg");
}
