// Case 2 against independent references: the planar arm's end posture against a dense
// brute-force search of the joint box for min f_e s.t. FK(q) = p; the upper limb's against
// random feasible postures (Newton projections of random seeds onto FK(q) = p), none of
// which may beat it; the baked-q* route against the direct solve; bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Cholesky>

#include "csef/baker/bake_tsef.hpp"
#include "csef/fields/numbers.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/tsef_presets.hpp"
#include "csef/planner/case2.hpp"
#include "planner_test_util.hpp"

using namespace csef;

namespace {

using csef::fields::kPi;

// Dense search: every node of a 0.0015 rad grid over [-pi, pi]^2 whose hand is within
// 2 mm of p; the one with the least f_e. Knows nothing of IK branches.
Eigen::Vector2d brute_force_planar(const fields::PlanarArm2& arm, const fields::CsefDefinition& f,
                                   const Eigen::Vector2d& p) {
  const int n = 4189;
  double best = 1e300;
  Eigen::Vector2d arg = Eigen::Vector2d::Zero();
  fields::JointVector q(2);
  for (int i = 0; i < n; ++i) {
    q[0] = -kPi + 2 * kPi * i / (n - 1);
    for (int j = 0; j < n; ++j) {
      q[1] = -kPi + 2 * kPi * j / (n - 1);
      if ((arm.fk(q) - p).squaredNorm() > 4e-6) continue;
      const double v = fields::evaluate(f, q).value;
      if (v < best) {
        best = v;
        arg = q;
      }
    }
  }
  return arg;
}

}  // namespace

TEST_CASE("case 2 planar arm ends at FK(q) = p in the brute-force ergonomic posture") {
  const fields::TsefSolver ik(fields::paper_planar2_tsef());
  const fields::PlanarArm2& arm = std::get<fields::PlanarArm2>(ik.definition().model);
  const fields::CsefDefinition& f = ik.definition().field;
  const auto grid = test::sample_grid<2>(f, arm.info().lower, arm.info().upper, 181);
  const planner::Case2Options o;
  const std::array<std::pair<Eigen::Vector2d, Eigen::Vector2d>, 3> cases{{
      {{-2.0, 2.5}, {0.9, 1.1}},   // start far from Omega, target near it
      {{0.3, 0.2}, {-0.6, -1.2}},  // target below the shoulder
      {{1.0, -2.0}, {1.4, 0.9}},   // near-stretched target
  }};
  for (const auto& [q0v, pv] : cases) {
    const fields::JointVector q0 = q0v;
    const planner::Plan plan = planner::plan_case2(grid, ik, q0, test::task2(pv[0], pv[1]), o);
    REQUIRE(plan.status == planner::PlanStatus::Reached);
    REQUIRE(test::all_finite(plan));
    const Eigen::Vector2d q_end = plan.q.back();
    CHECK((arm.fk(q_end) - pv).norm() <= o.tol_m);
    const Eigen::Vector2d ref = brute_force_planar(arm, f, pv);
    // The brute force's resolution: 2 mm of hand slack is ~2 mrad of joint slack.
    CHECK((q_end - ref).norm() < 5e-3);
    CHECK(plan.q.front() == q0);
    CHECK(plan.iterations + 1 == static_cast<int>(plan.q.size()));
    // Timed by the default rule: T = 15/8 L / (1 rad/s).
    REQUIRE(plan.time.size() == plan.q.size());
    double length = 0.0;
    for (std::size_t k = 1; k < plan.q.size(); ++k) length += (plan.q[k] - plan.q[k - 1]).norm();
    CHECK(plan.time.back() == Approx(1.875 * length).epsilon(1e-12));
  }
}

TEST_CASE("case 2 upper limb ends at FK(q) = p and no feasible posture beats it") {
  const fields::TsefSolver ik(fields::paper_upper_limb4_tsef());
  const fields::UpperLimb4& arm = std::get<fields::UpperLimb4>(ik.definition().model);
  const fields::CsefDefinition& f = ik.definition().field;
  const auto grid = test::sample_grid<4>(f, arm.info().lower, arm.info().upper, 25);
  const Eigen::Vector4d lo = arm.info().lower, hi = arm.info().upper;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int planned = 0;
  for (int c = 0; c < 4; ++c) {
    Eigen::Vector4d qt, q0v;
    for (int i = 0; i < 4; ++i) {
      qt[i] = lo[i] + (hi[i] - lo[i]) * (0.1 + 0.8 * u(rng));
      q0v[i] = lo[i] + (hi[i] - lo[i]) * (0.1 + 0.8 * u(rng));
    }
    const Eigen::Vector3d p = arm.fk(qt);
    fields::TaskVector pt(3);
    pt = p;
    const fields::JointVector q0 = q0v;
    const planner::Plan plan = planner::plan_case2(grid, ik, q0, pt, {});
    REQUIRE(plan.status == planner::PlanStatus::Reached);
    REQUIRE(test::all_finite(plan));
    const Eigen::Vector4d q_end = plan.q.back();
    CHECK((arm.fk(q_end) - p).norm() <= 1e-4);
    const double f_end = fields::evaluate(f, plan.q.back()).value;
    // 400 random seeds projected onto FK(q) = p by minimum-norm Newton steps.
    double best = 1e300;
    for (int s = 0; s < 400; ++s) {
      Eigen::Vector4d q;
      for (int i = 0; i < 4; ++i) q[i] = lo[i] + (hi[i] - lo[i]) * u(rng);
      for (int it = 0; it < 30; ++it) {
        const Eigen::Matrix<double, 3, 4> j = arm.jacobian(q);
        q += j.transpose() * (j * j.transpose()).ldlt().solve(p - arm.fk(q));
      }
      if ((arm.fk(q) - p).norm() > 1e-10) continue;
      if (((q - lo).array() < 0).any() || ((q - hi).array() > 0).any()) continue;
      best = std::min(best, fields::evaluate(f, fields::JointVector(q)).value);
    }
    CHECK(f_end <= best + 1e-6);
    ++planned;
  }
  CHECK(planned == 4);
}

TEST_CASE("case 2 from a baked q* layer matches the direct solve") {
  const fields::TsefDefinition def = fields::paper_planar2_tsef();
  const fields::TsefSolver ik(def);
  auto spec = baker::tsef_grid(def, 0.05);
  REQUIRE(spec.ok());
  baker::TsefBakeOptions bo;
  bo.quiet = true;
  bo.threads = 1;
  auto bake = baker::bake_tsef(def, *spec, bo);
  REQUIRE(bake.ok());
  auto baked =
      planner::make_baked_q_star(std::array<runtime::Axis, 2>{spec->axes[0], spec->axes[1]},
                                 bake->value, bake->q_star, 2, def.penalty);
  REQUIRE(baked.ok());
  for (const auto& pv :
       {Eigen::Vector2d(0.9, 1.1), Eigen::Vector2d(-0.63, -1.21), Eigen::Vector2d(1.2, 0.3)}) {
    const fields::TaskVector p = test::task2(pv[0], pv[1]);
    auto direct = planner::target_posture(ik, p);
    auto from_bake = planner::target_posture(ik, p, &*baked);
    REQUIRE(direct.ok());
    REQUIRE(from_bake.ok());
    CHECK((*direct - *from_bake).norm() < 1e-9);
  }
  SECTION("wrong layer size is a clear error") {
    auto bad =
        planner::make_baked_q_star(std::array<runtime::Axis, 2>{spec->axes[0], spec->axes[1]},
                                   bake->value, std::vector<float>(3), 2, def.penalty);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().find("q_star") != std::string::npos);
  }
}

TEST_CASE("case 2 bad input gets a status and no NaN path") {
  const fields::TsefSolver ik(fields::paper_planar2_tsef());
  const fields::PlanarArm2& arm = std::get<fields::PlanarArm2>(ik.definition().model);
  const auto grid =
      test::sample_grid<2>(ik.definition().field, arm.info().lower, arm.info().upper, 41);
  fields::JointVector q0(2);
  q0 << 0.1, 0.2;
  planner::Case2Options o;
  SECTION("NaN posture") {
    fields::JointVector bad = q0;
    bad[0] = std::nan("");
    const auto p = planner::plan_case2(grid, ik, bad, test::task2(1.0, 0.5), o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
    CHECK(test::all_finite(p));
  }
  SECTION("a start outside the joint limits is rejected, not clamped") {
    fields::JointVector out = q0;
    out[0] = -3.2;  // q1 in [-pi, pi]
    const auto p = planner::plan_case2(grid, ik, out, test::task2(1.0, 0.5), o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
    CHECK(p.q.empty());
    INFO(p.message);
    CHECK(p.message.find("joint 1 (q1) = -3.2 rad is outside its limits [-3.14159, 3.14159]") !=
          std::string::npos);
  }
  SECTION("NaN target") {
    const auto p = planner::plan_case2(grid, ik, q0, test::task2(std::nan(""), 0.5), o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
    CHECK(p.q.empty());
  }
  SECTION("target outside reach") {
    const auto p = planner::plan_case2(grid, ik, q0, test::task2(2.5, 0.0), o);
    CHECK(p.status == planner::PlanStatus::Unreachable);
    CHECK(p.message.find("reach") != std::string::npos);
    CHECK(p.q.empty());
  }
  SECTION("zero step") {
    o.potential.step = 0.0;
    const auto p = planner::plan_case2(grid, ik, q0, test::task2(1.0, 0.5), o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
    CHECK(p.message.find("step") != std::string::npos);
  }
  SECTION("solver of another model") {
    const fields::TsefSolver limb(fields::paper_upper_limb4_tsef());
    const auto p = planner::plan_case2(grid, limb, q0, test::task2(1.0, 0.5), o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
    CHECK(p.message.find("joints") != std::string::npos);
  }
  SECTION("same seed, same path") {
    const auto a = planner::plan_case2(grid, ik, q0, test::task2(1.0, 0.5), o);
    const auto b = planner::plan_case2(grid, ik, q0, test::task2(1.0, 0.5), o);
    REQUIRE(a.size() == b.size());
    CHECK(a.q.back() == b.q.back());
  }
}
