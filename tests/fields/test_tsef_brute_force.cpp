// The 4-DoF TSEF against an independent brute force at seeded random reachable targets,
// both arms. The brute force knows nothing of swivel angles or Euler branches: it samples
// (q1, q2, q3) on a 3 degree grid over the joint limits (q4 from |t| by the law of
// cosines), keeps the samples whose hand lies within 3.5 cm of the target, projects them
// onto FK(q) = t by Newton steps and walks each along the self-motion curve (the nullspace
// of J) while f_e decreases and the limits hold. Its minimum over all seeds is an upper
// bound on F_e reached by feasible configurations.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "csef/fields/numbers.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/tsef_presets.hpp"
#include "csef/verify/tsef_brute_force.hpp"

using namespace csef::fields;
namespace {

using Joints = UpperLimb4::Joints;
using csef::fields::kPi;

bool within_limits(const UpperLimb4& arm, const Joints& q) {
  for (int i = 0; i < 4; ++i)
    if (q[i] < arm.info().lower[i] || q[i] > arm.info().upper[i]) return false;
  return true;
}

double fe(const Joints& q) {
  static const CsefDefinition f = paper_upper_limb4_csef();
  const JointVector qv = q;
  return evaluate(f, qv).value;
}

// The shared brute force (csef::verify), denser than `csef verify` uses: seeds within 3.5 cm,
// the 40 best plus 40 spread over the rest, the nullspace walk down to 1e-11 rad.
double brute_force(const TsefDefinition& def, const Eigen::Vector3d& t) {
  csef::verify::BruteForceOptions o;
  o.step_rad = 3.0 * kPi / 180.0;
  o.near_m = 0.035;
  o.best_seeds = 40;
  o.spread_seeds = 40;
  o.min_step = 1e-11;
  TaskVector p(3);
  p << t.x(), t.y(), t.z();
  return csef::verify::brute_force_tsef(def, p + def.p0, o);
}

}  // namespace

TEST_CASE("tsef upper limb: the global minimum matches an independent brute force") {
  for (Side side : {Side::Right, Side::Left}) {
    const TsefSolver solver(paper_upper_limb4_tsef(side));
    REQUIRE(solver.ok());
    const UpperLimb4& arm = std::get<UpperLimb4>(solver.definition().model);
    std::mt19937_64 rng(side == Side::Right ? 31 : 32);
    double worst_above = 0.0, worst_below = 0.0;
    for (int k = 0; k < 25; ++k) {
      Joints q0;
      for (int i = 0; i < 4; ++i)
        q0[i] =
            std::uniform_real_distribution<double>(arm.info().lower[i], arm.info().upper[i])(rng);
      const Eigen::Vector3d t = arm.fk(q0);
      TaskVector p(3);
      p << t.x(), t.y(), t.z();
      const TsefSample s = solver.solve(p);
      REQUIRE(s.reachable());
      // Feasible: the projection reaches the target and respects the limits.
      const Joints qs = s.q_star;
      CHECK((arm.fk(qs) - t).norm() < 1e-9);
      CHECK(s.fk_error < 1e-9);
      CHECK(within_limits(arm, qs));
      CHECK(fe(qs) == Approx(s.value).margin(1e-12));
      CHECK(s.value <= fe(q0) + 1e-12);  // no worse than the configuration that made t
      const double bf = brute_force(solver.definition(), t);
      REQUIRE(std::isfinite(bf));
      // Global: never above the brute force (beyond its convergence tolerance) ...
      CHECK(s.value <= bf + 1e-6);
      // ... and, being feasible, not below it either unless the brute force stalled.
      CHECK(s.value >= bf - 1e-6);
      worst_above = std::max(worst_above, s.value - bf);
      worst_below = std::max(worst_below, bf - s.value);
    }
    INFO("worst TSEF - brute " << worst_above << ", worst brute - TSEF " << worst_below);
    CHECK(worst_above <= 1e-6);
  }
}
