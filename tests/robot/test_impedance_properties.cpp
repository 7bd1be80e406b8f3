// Properties of the impedance controller over seeded random states: the dynamically
// consistent nullspace torque has no task-space effect, the torque rate and torque limits
// hold under step references and random states, and non-finite inputs give the status and a
// finite, rate-limited torque.
#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "csef/robot/cartesian_impedance.hpp"
#include "robot_test_util.hpp"

using namespace csef;
using robot::CartesianImpedanceController;
using robot::CartesianPose;
using robot::ControlStatus;
using robot::ImpedanceOptions;
using robot::Vector7d;

namespace {

Vector7d random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector7d v;
  for (int i = 0; i < 7; ++i) v[i] = u(rng);
  return v;
}

}  // namespace

TEST_CASE("impedance: the nullspace torque is dynamically consistent, J M^-1 N^T tau_0 = 0") {
  std::mt19937_64 rng(11);
  ImpedanceOptions o;
  o.ramp_time = 0.0;
  o.filter = 1.0;
  o.max_torque_rate = 1e12;
  o.max_torque = Vector7d::Constant(1e9);
  o.rest_from_start = false;
  o.inertia_eigenvalue_floor = 1e-12;  // the guard off: Lambda is the exact inverse
  for (int trial = 0; trial < 200; ++trial) {
    robot::PandaState s = test::panda_state(test::random_posture(rng, 0.3));
    // Away from singularities.
    const Eigen::JacobiSVD<robot::Jacobian> svd(s.zero_jacobian);
    if (svd.singularValues()[5] < 0.05) continue;
    s.mass = test::random_spd(rng, 0.2, 3.0);
    s.has_mass = true;
    o.rest_posture = test::random_posture(rng);
    auto c = csef::test::make_controller(o);
    c.start(s);  // target = current pose, zero velocity: the task term is zero
    const auto out = c.update(s);
    REQUIRE(out.task_inertia);
    const Vector7d tau_ns = out.tau - s.coriolis;
    CHECK(tau_ns.norm() > 1e-2);  // the rest posture is far: a real nullspace torque
    // The task-space acceleration the torque causes, J M^-1 tau, is zero.
    const Vector7d minv_tau = s.mass.ldlt().solve(tau_ns);
    CHECK((s.zero_jacobian * minv_tau).norm() < 1e-9 * minv_tau.norm());
  }
}

TEST_CASE("impedance: without a mass matrix the projector removes the range of J^T") {
  // I - J^T (J J^T + lambda^2 I)^-1 J with a tiny lambda is the orthogonal projector onto
  // the nullspace of J: J N^T tau_0 = 0 up to lambda^2.
  std::mt19937_64 rng(12);
  ImpedanceOptions o;
  o.ramp_time = 0.0;
  o.max_torque_rate = 1e12;
  o.max_torque = Vector7d::Constant(1e9);
  o.rest_from_start = false;
  o.pseudoinverse_damping = 1e-7;
  for (int trial = 0; trial < 100; ++trial) {
    robot::PandaState s = test::panda_state(test::random_posture(rng, 0.3));
    const Eigen::JacobiSVD<robot::Jacobian> svd(s.zero_jacobian);
    if (svd.singularValues()[5] < 0.05) continue;
    o.rest_posture = test::random_posture(rng);
    auto c = csef::test::make_controller(o);
    c.start(s);
    const auto out = c.update(s);
    CHECK_FALSE(out.task_inertia);
    CHECK((s.zero_jacobian * out.tau).norm() < 1e-9 * out.tau.norm());
  }
}

TEST_CASE("impedance: torque rate and torque limits hold under random states and steps") {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const ImpedanceOptions o;  // the defaults: 1 Nm per tick, 87/12 Nm
  const Vector7d tau_max = robot::to_vector7(robot::kPandaTauMax);
  long checked = 0, saturated = 0;
  for (int episode = 0; episode < 40; ++episode) {
    auto c = csef::test::make_controller(o);
    robot::PandaState s = test::panda_state(test::random_posture(rng));
    c.start(s);
    Vector7d prev = Vector7d::Zero();
    for (int tick = 0; tick < 250; ++tick) {
      // A new random state every tick (not a physical motion: the worst case for the
      // limiter), sometimes with a mass matrix, sometimes far from the target.
      s = test::panda_state(test::random_posture(rng), random_vector(rng, 2.0));
      s.coriolis = random_vector(rng, 5.0);
      s.has_mass = u(rng) < 0.5;
      if (s.has_mass) s.mass = test::random_spd(rng, 0.01, 5.0);
      if (tick % 50 == 0) {
        CartesianPose t;
        t.position = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng)) * 2.0;
        t.orientation = Eigen::Quaterniond::UnitRandom();
        REQUIRE(c.set_target(t));
        REQUIRE(c.set_stiffness(100.0 + 1900.0 * u(rng), 5.0 + 195.0 * u(rng)));
      }
      const auto out = c.update(s);
      REQUIRE(out.tau.allFinite());
      CHECK((out.tau.cwiseAbs() - tau_max).maxCoeff() <= 1e-12);
      CHECK((out.tau - prev).cwiseAbs().maxCoeff() <= 1.0 + 1e-12);
      if (out.status == ControlStatus::Saturated) ++saturated;
      prev = out.tau;
      ++checked;
    }
  }
  CHECK(checked == 10000);
  CHECK(saturated > 1000);  // the property was exercised, not vacuous
}

TEST_CASE("impedance: non-finite inputs give the status and a finite, rate-limited torque") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ImpedanceOptions o;
  o.max_torque_rate = 1e12;  // to see the safe torque itself
  const robot::PandaState good = test::panda_state(test::ready_posture(), Vector7d::Constant(0.2));
  struct Case {
    const char* what;
    robot::PandaState s;
    bool dq_bad;
  };
  std::vector<Case> cases;
  for (int k = 0; k < 6; ++k) {
    Case c{"", good, false};
    switch (k) {
      case 0:
        c.what = "q";
        c.s.q[2] = nan;
        break;
      case 1:
        c.what = "dq";
        c.s.dq[0] = inf;
        c.dq_bad = true;
        break;
      case 2:
        c.what = "O_T_EE";
        c.s.O_T_EE.matrix()(0, 3) = nan;
        break;
      case 3:
        c.what = "jacobian";
        c.s.zero_jacobian(3, 3) = -inf;
        break;
      case 4:
        c.what = "coriolis";
        c.s.coriolis[6] = nan;
        break;
      default:
        c.what = "mass";
        c.s.has_mass = true;
        c.s.mass(1, 2) = nan;
        break;
    }
    cases.push_back(c);
  }
  for (const auto& k : cases) {
    INFO(k.what);
    auto c = csef::test::make_controller(o);
    c.start(good);
    const auto out = c.update(k.s);
    CHECK(out.status == ControlStatus::NonFiniteInput);
    REQUIRE(out.tau.allFinite());
    if (k.dq_bad) {
      CHECK(out.tau.isZero());
    } else {
      CHECK((out.tau + o.safe_joint_damping * k.s.dq).norm() < 1e-12);
    }
    // Recovers on the next good state.
    CHECK(c.update(good).status != ControlStatus::NonFiniteInput);
  }
  // With the default rate limit the safe torque is reached at 1 Nm per tick, never a jump.
  auto c = csef::test::make_controller(ImpedanceOptions{});
  c.start(good);
  robot::PandaState bad = good;
  bad.q[0] = nan;
  bad.dq = Vector7d::Constant(10.0);  // safe torque -50 Nm on every joint
  Vector7d prev = Vector7d::Zero();
  for (int i = 0; i < 100; ++i) {
    const auto out = c.update(bad);
    CHECK((out.tau - prev).cwiseAbs().maxCoeff() <= 1.0 + 1e-12);
    prev = out.tau;
  }
  CHECK(prev[0] == Approx(-50.0));
  CHECK(prev[6] == Approx(-12.0));  // clamped to the wrist joints' 12 Nm
}

TEST_CASE("impedance: near a singularity the guarded task inertia keeps the torque bounded") {
  // J loses rank (a zero row: the EE cannot move along base x): A = J M^-1 J^T has a zero
  // eigenvalue, raised to the floor, so Lambda <= 1 / floor and the damping stays finite.
  ImpedanceOptions o;
  o.ramp_time = 0.0;
  o.max_torque_rate = 1e12;
  o.max_torque = Vector7d::Constant(1e9);
  robot::PandaState s = test::panda_state(test::ready_posture(), Vector7d::Constant(0.1));
  s.zero_jacobian.row(0).setZero();
  s.mass = Vector7d::Constant(1.0).asDiagonal();
  s.has_mass = true;
  auto c = csef::test::make_controller(o);
  c.start(s);
  const auto out = c.update(s);
  CHECK(out.task_inertia);
  REQUIRE(out.tau.allFinite());
  // |D| <= zeta (2 |Lambda^1/2| |K^1/2|) with |Lambda^1/2| <= floor^-1/2 = 10.
  const robot::Vector6d v = s.zero_jacobian * s.dq;
  CHECK(out.wrench.norm() <= 2.0 * 10.0 * std::sqrt(200.0) * v.norm() + 1e-9);
}
