// Planar 2-DoF TSEF against the closed form: the branch count across the annulus, and
// F_e = min over the two elbow branches of f_e at the geometric IK solutions, computed here
// independently (law of cosines on the shoulder angle rather than the elbow angle).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "csef/fields/models/planar2/ik_planar2.hpp"
#include "csef/fields/numbers.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/tsef.hpp"
#include "csef/fields/tsef_presets.hpp"

using namespace csef::fields;
namespace {

using csef::fields::kPi;

double wrap_pi(double x) { return std::remainder(x, 2.0 * kPi); }

// Independent closed form: the shoulder sits at angle atan2(y, x) -+ alpha from the target
// with cos alpha = (r^2 + l1^2 - l2^2) / (2 l1 r); the elbow angle follows from the
// direction of the forearm.
double closed_form_tsef(const Eigen::Vector2d& t, double l1, double l2, int* branches) {
  const double r = t.norm();
  const double ca = std::clamp((r * r + l1 * l1 - l2 * l2) / (2.0 * l1 * r), -1.0, 1.0);
  const double alpha = std::acos(ca);
  const CsefDefinition f = paper_planar2_csef();
  double best = 1e300;
  const int n = (alpha == 0.0 || alpha == kPi) ? 1 : 2;
  for (int s = 0; s < n; ++s) {
    const double q1 = std::atan2(t.y(), t.x()) + (s == 0 ? -alpha : alpha);
    const Eigen::Vector2d elbow(l1 * std::cos(q1), l1 * std::sin(q1));
    const Eigen::Vector2d fore = t - elbow;
    const double q2 = std::atan2(fore.y(), fore.x()) - q1;
    JointVector q(2);
    q << wrap_pi(q1), wrap_pi(q2);
    best = std::min(best, evaluate(f, q).value);
  }
  *branches = n;
  return best;
}

Eigen::Vector2d polar(double r, double a) { return {r * std::cos(a), r * std::sin(a)}; }

}  // namespace

TEST_CASE("tsef planar2: two branches inside the annulus, one on it, none outside") {
  const TsefSolver solver(paper_planar2_tsef());
  REQUIRE(solver.ok());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ang(-kPi, kPi), rad(0.2 + 1e-6, 1.8 - 1e-6);
  for (int k = 0; k < 500; ++k) {
    const auto s = solver.solve(polar(rad(rng), ang(rng)));
    REQUIRE(s.reachable());
    CHECK(s.branch_count == 2);
    CHECK(s.runner_up >= s.value);
    CHECK(s.runner_up < solver.definition().penalty);
  }
  for (double r : {0.2, 1.8}) {
    for (int k = 0; k < 50; ++k) {
      const auto s = solver.solve(polar(r, ang(rng)));
      REQUIRE(s.reachable());
      CHECK(s.branch_count == 1);
      CHECK(s.runner_up == solver.definition().penalty);
      CHECK(s.fk_error < 1e-9);
    }
  }
  for (double r : {0.0, 0.1, 0.2 - 1e-6, 1.8 + 1e-6, 2.5}) {
    const auto s = solver.solve(polar(r, ang(rng)));
    CHECK(s.status == TsefStatus::Unreachable);
    CHECK(s.branch_count == 0);
    CHECK(s.value == solver.definition().penalty);
    CHECK(s.q_star.isZero());
    CHECK(s.gradient.isZero());
  }
}

TEST_CASE("tsef planar2: values equal the closed-form minimum over the elbow branches") {
  const TsefSolver solver(paper_planar2_tsef());
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> ang(-kPi, kPi), rad(0.2, 1.8);
  int nonzero = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d t = polar(rad(rng), ang(rng));
    int n = 0;
    const double ref = closed_form_tsef(t, 1.0, 0.8, &n);
    const auto s = solver.solve(t);
    REQUIRE(s.reachable());
    CHECK(s.value == Approx(ref).margin(1e-9));
    CHECK(s.fk_error < 1e-9);
    CHECK(s.q_star.cwiseAbs().maxCoeff() <= kPi);
    CHECK(evaluate(paper_planar2_csef(), s.q_star).value == Approx(s.value).margin(1e-12));
    nonzero += s.value > 0.0;
  }
  CHECK(nonzero > 1000);  // the ball region covers only part of the annulus
}

TEST_CASE("tsef planar2: the analytic gradient matches central differences of F_e") {
  const TsefSolver solver(paper_planar2_tsef());
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> ang(-kPi, kPi), rad(0.3, 1.7);
  int checked = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d t = polar(rad(rng), ang(rng));
    const auto s = solver.solve(t);
    // Away from branch switches (runner-up close), the ball (F = 0) and the +-pi wrap.
    if (s.runner_up - s.value < 1e-3 || s.value < 1e-3 || kPi - std::abs(s.q_star[0]) < 1e-3 ||
        kPi - std::abs(s.q_star[1]) < 1e-3)
      continue;
    const double h = 1e-6;
    Eigen::Vector2d fd;
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e[i] = h;
      fd[i] = (solver.solve(t + e).value - solver.solve(t - e).value) / (2 * h);
    }
    CHECK((s.gradient - fd).norm() <= 1e-4 * std::max(1.0, fd.norm()));
    ++checked;
  }
  CHECK(checked > 200);
}

TEST_CASE("ik planar2: both branches reach the target") {
  const PlanarArm2 arm(1.0, 0.8);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d q(u(rng), u(rng));
    const Eigen::Vector2d t = arm.fk(q);
    const auto br = ik_planar2(arm, t);
    REQUIRE(br.count >= 1);
    bool found = false;
    for (int b = 0; b < br.count; ++b) {
      CHECK((arm.fk(br.q[b]) - t).norm() < 1e-12);
      found |= std::abs(wrap_pi(br.q[b][0] - q[0])) < 1e-7 &&
               std::abs(wrap_pi(br.q[b][1] - q[1])) < 1e-7;
    }
    CHECK(found);
  }
}

TEST_CASE("tsef: bad definitions and inputs are rejected in one line") {
  TsefDefinition d = paper_planar2_tsef();
  d.penalty = 1.0;  // below max f_e over [-pi, pi]^2
  CHECK(validate(d).error().find("penalty") == 0);
  d = paper_planar2_tsef();
  d.p0 = TaskVector::Zero(3);
  CHECK(validate(d).error().find("p0") == 0);
  d = paper_planar2_tsef();
  d.field = paper_upper_limb4_csef();
  CHECK(validate(d).error().find("tsef field") == 0);
  d = paper_upper_limb4_tsef();
  d.swivel_samples = 3;
  CHECK(validate(d).error().find("swivel_samples") == 0);
  d = paper_upper_limb4_tsef();
  d.damping = -1.0;
  CHECK(validate(d).error().find("damping") == 0);
  for (const auto& e : {validate(d).error()}) CHECK(e.find('\n') == std::string::npos);
  const TsefSolver bad(d);
  CHECK_FALSE(bad.ok());
  CHECK(bad.solve(TaskVector::Zero(3)).status == TsefStatus::InvalidInput);
  const TsefSolver good(paper_upper_limb4_tsef());
  CHECK(good.solve(TaskVector::Zero(2)).status == TsefStatus::InvalidInput);
  TaskVector nan_p = TaskVector::Zero(3);
  nan_p[1] = std::nan("");
  const auto s = good.solve(nan_p);
  CHECK(s.status == TsefStatus::InvalidInput);
  CHECK(s.value == good.definition().penalty);
  CHECK(s.q_star.size() == 4);
  CHECK(s.gradient.size() == 3);
}
