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

#include <Eigen/SVD>

#include "csef/fields/presets.hpp"
#include "csef/fields/tsef_presets.hpp"

using namespace csef::fields;
namespace {

using Joints = UpperLimb4::Joints;
constexpr double kPi = std::numbers::pi;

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

// Minimum-norm Newton steps onto FK(q) = t.
bool project(const UpperLimb4& arm, const Eigen::Vector3d& t, Joints& q) {
  for (int it = 0; it < 8; ++it) {
    const Eigen::Vector3d e = t - arm.fk(q);
    if (e.norm() < 1e-13) return true;
    const Eigen::Matrix<double, 3, 4> j = arm.jacobian(q);
    const Eigen::Matrix3d jjt = j * j.transpose();
    q += j.transpose() * jjt.ldlt().solve(e);
  }
  return (t - arm.fk(q)).norm() < 1e-12;
}

double refine(const UpperLimb4& arm, const Eigen::Vector3d& t, Joints q, Joints* best_q) {
  if (!project(arm, t, q) || !within_limits(arm, q)) return 1e300;
  double f = fe(q), step = 0.05;
  while (step > 1e-11) {
    const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 4>> svd(arm.jacobian(q), Eigen::ComputeFullV);
    const Eigen::Vector4d n = svd.matrixV().col(3);
    bool improved = false;
    for (double dir : {1.0, -1.0}) {
      Joints c = q + dir * step * n;
      if (project(arm, t, c) && within_limits(arm, c) && fe(c) < f) {
        q = c;
        f = fe(c);
        improved = true;
        break;
      }
    }
    step *= improved ? 1.5 : 0.5;
  }
  *best_q = q;
  return f;
}

double brute_force(const UpperLimb4& arm, const Eigen::Vector3d& t, std::mt19937_64& rng) {
  const ArmSegments s = arm.segments();
  const double c = (t.squaredNorm() - s.upper_arm * s.upper_arm - s.forearm * s.forearm) /
                   (2 * s.upper_arm * s.forearm);
  const double q4 = std::acos(std::clamp(c, -1.0, 1.0)) - kPi / 2;
  struct Seed {
    double f;
    Joints q;
  };
  std::vector<Seed> kept;
  const double step = 3.0 * kPi / 180.0;
  const auto& lo = arm.info().lower;
  const auto& hi = arm.info().upper;
  for (double q1 = lo[0]; q1 <= hi[0]; q1 += step)
    for (double q2 = lo[1]; q2 <= hi[1]; q2 += step)
      for (double q3 = lo[2]; q3 <= hi[2]; q3 += step) {
        const Joints q(q1, q2, q3, q4);
        if ((arm.fk(q) - t).norm() < 0.035) kept.push_back({fe(q), q});
      }
  std::sort(kept.begin(), kept.end(), [](const Seed& a, const Seed& b) { return a.f < b.f; });
  std::vector<Seed> seeds(kept.begin(), kept.begin() + std::min<std::size_t>(40, kept.size()));
  if (kept.size() > 40) {
    std::uniform_int_distribution<std::size_t> pick(40, kept.size() - 1);
    for (int k = 0; k < 40; ++k) seeds.push_back(kept[pick(rng)]);
  }
  double best = 1e300;
  for (const Seed& sd : seeds) {
    Joints q;
    best = std::min(best, refine(arm, t, sd.q, &q));
  }
  return best;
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
      const double bf = brute_force(arm, t, rng);
      REQUIRE(bf < 1e299);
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
