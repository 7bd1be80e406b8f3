// The upper-limb swivel IK: every configuration of the family reaches the target, the
// generating configuration of a target lies on one of the reported arcs, q is continuous
// and feasible along every arc, and the sweep density has converged.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "csef/fields/models/upper_limb4/ik_swivel.hpp"
#include "csef/fields/numbers.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/tsef_presets.hpp"

using namespace csef::fields;
namespace {

using csef::fields::kPi;

UpperLimb4::Joints random_q(const UpperLimb4& arm, std::mt19937_64& rng) {
  UpperLimb4::Joints q;
  for (int i = 0; i < 4; ++i) {
    std::uniform_real_distribution<double> u(arm.info().lower[i], arm.info().upper[i]);
    q[i] = u(rng);
  }
  return q;
}

// The swivel angle of a rotation R in the family R(phi) = C + cos(phi) D + sin(phi) B:
// D and B are orthogonal with squared Frobenius norm 2, so project onto them.
double swivel_angle_of(const SwivelFamily& fam, const Eigen::Matrix3d& r) {
  const Eigen::Matrix3d c = 0.5 * (fam.rotation(0.0) + fam.rotation(kPi));
  const Eigen::Matrix3d d = fam.rotation(0.0) - c;
  const Eigen::Matrix3d b = fam.rotation(kPi / 2) - c;
  return std::atan2((r - c).cwiseProduct(b).sum(), (r - c).cwiseProduct(d).sum());
}

bool on_arc(const SwivelArc& a, double phi) {
  if (a.full_circle) return true;
  const double x = a.begin + std::fmod(std::fmod(phi - a.begin, 2 * kPi) + 2 * kPi, 2 * kPi);
  return x <= a.end + 1e-9;
}

}  // namespace

TEST_CASE("swivel: every member of the family reaches the target, on both branches") {
  for (Side side : {Side::Right, Side::Left}) {
    const UpperLimb4 arm(ArmSegments::from_height(1.75), side);
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(0.0, 2 * kPi);
    for (int k = 0; k < 200; ++k) {
      const UpperLimb4::Joints q = random_q(arm, rng);
      const Eigen::Vector3d t = arm.fk(q);
      const SwivelFamily fam(arm, t);
      REQUIRE(fam.reachable());
      CHECK(fam.q4() == Approx(q[3]).margin(1e-9));
      for (int j = 0; j < 5; ++j) {
        const double phi = u(rng);
        for (int b = 0; b < 2; ++b) CHECK((arm.fk(fam.joints(b, phi)) - t).norm() < 1e-12);
        const auto q0 = fam.joints(0, phi), q1 = fam.joints(1, phi);
        CHECK(std::cos(q0[1]) >= -1e-12);
        CHECK(std::cos(q1[1]) <= 1e-12);
      }
    }
  }
}

TEST_CASE("swivel: the generating configuration lies on a reported feasible arc") {
  const CsefDefinition f = paper_upper_limb4_csef();
  for (Side side : {Side::Right, Side::Left}) {
    const UpperLimb4 arm(ArmSegments::from_height(1.75), side);
    const SwivelSweep sweep(kDefaultSwivelSamples);
    std::mt19937_64 rng(22);
    for (int k = 0; k < 500; ++k) {
      const UpperLimb4::Joints q = random_q(arm, rng);
      const Eigen::Vector3d t = arm.fk(q);
      const SwivelFamily fam(arm, t);
      SwivelSolution sol;
      solve_swivel(fam, sweep, &f, sol);
      REQUIRE(sol.reachable);
      REQUIRE_FALSE(sol.overflow);
      const double phi = swivel_angle_of(fam, UpperLimb4::shoulder_rotation(q));
      const int b = std::cos(q[1]) >= 0.0 ? 0 : 1;
      CHECK((fam.joints(b, phi) - q).cwiseAbs().maxCoeff() < 1e-9);
      bool found = false;
      for (int i = 0; i < sol.count; ++i)
        found |= sol.arcs[i].branch == b && on_arc(sol.arcs[i], phi);
      CHECK(found);
      // ... and the minimum over all arcs is no worse than this configuration.
      double best = 1e300;
      for (int i = 0; i < sol.count; ++i) best = std::min(best, sol.arcs[i].value);
      JointVector qv = q;
      CHECK(best <= evaluate(f, qv).value + 1e-12);
    }
  }
}

TEST_CASE("swivel: q is continuous and within the limits along every arc") {
  const UpperLimb4 arm;
  const SwivelSweep sweep(kDefaultSwivelSamples);
  std::mt19937_64 rng(23);
  int arcs = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d t = arm.fk(random_q(arm, rng));
    const SwivelFamily fam(arm, t);
    SwivelSolution sol;
    solve_swivel(fam, sweep, nullptr, sol);
    for (int i = 0; i < sol.count; ++i) {
      const SwivelArc& a = sol.arcs[i];
      CHECK(a.end >= a.begin);
      const int steps = 400;
      UpperLimb4::Joints prev = fam.joints(a.branch, a.begin);
      double max_step = 0.0;
      for (int s = 0; s <= steps; ++s) {
        const double phi = a.begin + (a.end - a.begin) * s / steps;
        const UpperLimb4::Joints q = fam.joints(a.branch, phi);
        CHECK(fam.margin(q) <= 1e-12);
        max_step = std::max(max_step, (q - prev).cwiseAbs().maxCoeff());
        prev = q;
      }
      // A jump would be a 2 pi wrap or a branch swap: far above a smooth step.
      CHECK(max_step < 0.5);
      ++arcs;
    }
  }
  CHECK(arcs > 200);
}

TEST_CASE("swivel: the default sweep has converged (vs 1024 samples, 0.02 rad steps)") {
  for (Side side : {Side::Right, Side::Left}) {
    TsefDefinition coarse = paper_upper_limb4_tsef(side), fine = coarse;
    fine.swivel_samples = 1024;
    fine.swivel_joint_step = 0.02;
    const TsefSolver a(coarse), b(fine);
    const UpperLimb4& arm = std::get<UpperLimb4>(coarse.model);
    std::mt19937_64 rng(24);
    std::uniform_real_distribution<double> u(-0.7, 0.7);
    int reachable = 0, value_mismatch = 0, count_mismatch = 0;
    for (int k = 0; k < 1500; ++k) {
      TaskVector p(3);
      if (k % 2 == 0) {
        p << u(rng), u(rng), u(rng);
      } else {
        const Eigen::Vector3d t = arm.fk(random_q(arm, rng));
        p << t.x(), t.y(), t.z();
      }
      const auto sa = a.solve(p), sb = b.solve(p);
      REQUIRE(sa.status == sb.status);
      if (!sa.reachable()) continue;
      ++reachable;
      value_mismatch += std::abs(sa.value - sb.value) > 1e-9;
      count_mismatch += sa.branch_count != sb.branch_count;
      CHECK(sa.value == Approx(sb.value).margin(1e-9));
    }
    INFO("reachable " << reachable << ", value mismatches " << value_mismatch
                      << ", branch-count mismatches " << count_mismatch);
    CHECK(reachable > 700);
    CHECK(value_mismatch == 0);
    CHECK(count_mismatch == 0);
  }
}
