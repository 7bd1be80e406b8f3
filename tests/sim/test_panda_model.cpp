// PandaModel against independent references: Craig's DH product written out, finite
// differences of FK and of the potential energy, the composite of link Jacobians for M(q),
// and energy conservation of the unforced frictionless arm.
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "csef/fields/numbers.hpp"
#include "csef/sim/panda_model.hpp"

using csef::sim::Matrix7;
using csef::sim::PandaModel;
using csef::sim::Vector7;

namespace {

using csef::fields::kPi;

PandaModel make_model(bool hand = true) {
  csef::sim::PandaModelOptions o;
  o.with_hand = hand;
  auto m = PandaModel::create(o);
  REQUIRE(m.ok());
  return std::move(m.value());
}

// Random configurations within (most of) the Panda's joint limits.
Vector7 random_q(std::mt19937& rng) {
  const Vector7 lo = (Vector7() << -2.8, -1.7, -2.8, -3.0, -2.8, 0.0, -2.8).finished();
  const Vector7 hi = (Vector7() << 2.8, 1.7, 2.8, -0.1, 2.8, 3.7, 2.8).finished();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vector7 q;
  for (int i = 0; i < 7; ++i) q(i) = lo(i) + u(rng) * (hi(i) - lo(i));
  return q;
}

// Craig (modified) DH: RotX(alpha) TransX(a) RotZ(theta) TransZ(d), written out.
Eigen::Isometry3d craig(double a, double d, double alpha, double theta) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  t.translate(Eigen::Vector3d(a, 0, 0));
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0, 0, d));
  return t;
}

Eigen::Isometry3d craig_frame(const Vector7& q, int link) {
  const double a[8] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0};
  const double d[8] = {0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107};
  const double al[8] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2, 0};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < link; ++i) t = t * craig(a[i], d[i], al[i], i < 7 ? q(i) : 0.0);
  return t;
}

Eigen::Vector3d vee_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

}  // namespace

TEST_CASE("Panda flange at q = 0 is at (0.088, 0, 0.926) m", "[sim][panda]") {
  const PandaModel m = make_model();
  const Eigen::Isometry3d f = m.flange_pose(Vector7::Zero());
  CHECK((f.translation() - Eigen::Vector3d(0.088, 0.0, 0.926)).norm() < 1e-12);
  // Flange z points down at q = 0 (Franka's zero pose).
  CHECK((f.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  // The Franka Hand's TCP 0.1034 m further along the flange z.
  CHECK((m.ee_pose(Vector7::Zero()).translation() - Eigen::Vector3d(0.088, 0, 0.926 - 0.1034))
            .norm() < 1e-12);
}

TEST_CASE("Panda link frames equal the Craig DH product", "[sim][panda]") {
  const PandaModel m = make_model();
  std::mt19937 rng(7);
  for (int n = 0; n < 50; ++n) {
    const Vector7 q = random_q(rng);
    for (int i = 1; i <= 7; ++i)
      CHECK((m.link_pose(q, i).matrix() - craig_frame(q, i).matrix()).norm() < 1e-12);
    CHECK((m.flange_pose(q).matrix() - craig_frame(q, 8).matrix()).norm() < 1e-12);
  }
}

TEST_CASE("Panda zero Jacobian equals finite differences of FK", "[sim][panda]") {
  const PandaModel m = make_model();
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int n = 0; n < 30; ++n) {
    const Vector7 q = random_q(rng);
    const csef::sim::Jacobian6x7 j = m.zero_jacobian(q);
    for (int k = 0; k < 7; ++k) {
      Vector7 qp = q, qm = q;
      qp(k) += h;
      qm(k) -= h;
      const Eigen::Isometry3d tp = m.ee_pose(qp), tm = m.ee_pose(qm);
      const Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2 * h);
      const Eigen::Vector3d w = vee_log(tp.linear() * tm.linear().transpose()) / (2 * h);
      // Central differences: truncation ~h^2, rounding ~1e-16/h = 1e-10.
      CHECK((j.col(k).head<3>() - v).norm() < 1e-8);
      CHECK((j.col(k).tail<3>() - w).norm() < 1e-8);
    }
  }
}

TEST_CASE("Panda ee_kinematics equals KDL's FK and Jacobian solvers", "[sim][panda]") {
  const PandaModel m = make_model();
  std::mt19937 rng(12);
  for (int n = 0; n < 100; ++n) {
    const Vector7 q = random_q(rng);
    Eigen::Isometry3d ee;
    csef::sim::Jacobian6x7 j;
    m.ee_kinematics(q, ee, j);
    CHECK((ee.matrix() - m.ee_pose(q).matrix()).cwiseAbs().maxCoeff() < 1e-14);
    CHECK((j - m.zero_jacobian(q)).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("Panda mass matrix is symmetric positive definite", "[sim][panda]") {
  const PandaModel m = make_model();
  std::mt19937 rng(3);
  for (int n = 0; n < 200; ++n) {
    const Matrix7 mq = m.mass(random_q(rng));
    CHECK((mq - mq.transpose()).norm() < 1e-12);
    const Eigen::SelfAdjointEigenSolver<Matrix7> eig(mq);
    CHECK(eig.eigenvalues().minCoeff() > 1e-3);
  }
}

TEST_CASE("Panda M(q) equals the sum over links of J_i^T M_i J_i", "[sim][panda]") {
  // Independent of KDL's inertia handling: each link's spatial inertia from Gaz's
  // parameters in its Craig frame, with link Jacobians from finite differences of the
  // frames (the hand rides on the flange).
  for (bool hand : {true, false}) {
    const PandaModel m = make_model(hand);
    std::mt19937 rng(5);
    const double h = 1e-6;
    for (int n = 0; n < 10; ++n) {
      const Vector7 q = random_q(rng);
      Matrix7 expected = Matrix7::Zero();
      for (int i = 1; i <= (hand ? 8 : 7); ++i) {
        const csef::sim::LinkInertia l = csef::sim::panda_link_inertia(i);
        auto frame = [&](const Vector7& x) {
          return i == 8 ? m.flange_pose(x) : m.link_pose(x, i);
        };
        Eigen::Matrix<double, 3, 7> jv, jw;
        for (int k = 0; k < 7; ++k) {
          Vector7 qp = q, qm = q;
          qp(k) += h;
          qm(k) -= h;
          const Eigen::Isometry3d tp = frame(qp), tm = frame(qm);
          jv.col(k) = (tp * l.com - tm * l.com) / (2 * h);
          jw.col(k) = vee_log(tp.linear() * tm.linear().transpose()) / (2 * h);
        }
        const Eigen::Matrix3d r = frame(q).linear();
        expected +=
            l.mass * jv.transpose() * jv + jw.transpose() * (r * l.inertia * r.transpose()) * jw;
      }
      // Finite-difference Jacobians good to ~1e-9; M entries are O(1) kg m^2.
      CHECK((m.mass(q) - expected).cwiseAbs().maxCoeff() < 1e-7);
    }
  }
}

TEST_CASE("Panda gravity torques are the gradient of the potential energy", "[sim][panda]") {
  const PandaModel m = make_model();
  std::mt19937 rng(13);
  const double h = 1e-5;
  for (int n = 0; n < 30; ++n) {
    const Vector7 q = random_q(rng);
    const Vector7 g = m.gravity(q);
    for (int k = 0; k < 7; ++k) {
      Vector7 qp = q, qm = q;
      qp(k) += h;
      qm(k) -= h;
      const double fd = (m.potential_energy(qp) - m.potential_energy(qm)) / (2 * h);
      // V ~ 30 J: rounding 1e-14 / 1e-5 = 1e-9 Nm, truncation ~h^2 * V''' ~ 1e-9 Nm.
      CHECK(std::abs(g(k) - fd) < 1e-7);
    }
  }
  // At q = 0 joint 1 carries no gravity (vertical axis).
  CHECK(std::abs(m.gravity(Vector7::Zero())(0)) < 1e-12);
}

TEST_CASE("Unforced frictionless Panda conserves energy (RK4, 0.1 ms, 1 s)", "[sim][panda]") {
  const PandaModel m = make_model();
  Vector7 q = (Vector7() << 0.3, -0.5, 0.2, -2.0, 0.4, 1.5, 0.6).finished();
  Vector7 dq = (Vector7() << 0.5, -0.3, 0.8, 0.2, -1.0, 0.6, 1.5).finished();
  const Vector7 zero = Vector7::Zero();
  auto energy = [&](const Vector7& x, const Vector7& v) {
    return m.kinetic_energy(x, v) + m.potential_energy(x);
  };
  const double e0 = energy(q, dq);
  const double dt = 1e-4;
  double max_drift = 0.0, max_kinetic = 0.0;
  for (int step = 0; step < 10000; ++step) {
    const Vector7 a1 = m.acceleration(q, dq, zero);
    const Vector7 v1 = dq;
    const Vector7 a2 = m.acceleration(q + 0.5 * dt * v1, dq + 0.5 * dt * a1, zero);
    const Vector7 v2 = dq + 0.5 * dt * a1;
    const Vector7 a3 = m.acceleration(q + 0.5 * dt * v2, dq + 0.5 * dt * a2, zero);
    const Vector7 v3 = dq + 0.5 * dt * a2;
    const Vector7 a4 = m.acceleration(q + dt * v3, dq + dt * a3, zero);
    const Vector7 v4 = dq + dt * a3;
    q += dt / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    dq += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    max_drift = std::max(max_drift, std::abs(energy(q, dq) - e0));
    max_kinetic = std::max(max_kinetic, m.kinetic_energy(q, dq));
  }
  INFO("max |E - E0| = " << max_drift << " J, max kinetic " << max_kinetic << " J");
  CHECK(max_kinetic > 5.0);  // the arm really falls and swings
  // RK4 local error O(dt^5): measured drift 1.3e-9 J with 90 J of kinetic energy; the bound
  // leaves a factor ~80, while a wrong C(q, dq) dq (e.g. dropping it) drifts by joules.
  CHECK(max_drift < 1e-7);
}

TEST_CASE("Gaz friction is zero at rest and opposes the sign of motion", "[sim][panda]") {
  CHECK(csef::sim::panda_friction(Vector7::Zero()).norm() < 1e-15);
  const Vector7 f = csef::sim::panda_friction(Vector7::Constant(1.0));
  const Vector7 b = csef::sim::panda_friction(Vector7::Constant(-1.0));
  for (int i = 0; i < 7; ++i) {
    CHECK(f(i) > 0.0);
    CHECK(b(i) < 0.0);
  }
}

TEST_CASE("Panda model rejects non-finite options", "[sim][panda]") {
  csef::sim::PandaModelOptions o;
  o.gravity.x() = std::nan("");
  const auto m = PandaModel::create(o);
  REQUIRE_FALSE(m.ok());
  CHECK(m.error().find("gravity") != std::string::npos);
}
