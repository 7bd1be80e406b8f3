// The online planner: following its references reproduces the offline planners' paths
// (same rule, same seed), it recovers from a lagging human, and bad input holds the last
// reference.
#include <catch2/catch.hpp>

#include <cmath>

#include "csef/fields/presets.hpp"
#include "csef/planner/case1.hpp"
#include "csef/planner/online.hpp"
#include "planner_test_util.hpp"

using namespace csef;
using Online2 = planner::OnlinePlanner<fields::PlanarArm2>;

namespace {
runtime::Grid<2> paper_grid(const fields::PlanarArm2& arm) {
  return test::sample_grid<2>(fields::paper_planar2_csef(), arm.info().lower, arm.info().upper,
                              181);
}
}  // namespace

TEST_CASE("online steps followed exactly reproduce the Case 2 walk") {
  const fields::PlanarArm2 arm;
  const auto grid = paper_grid(arm);
  const Eigen::Vector2d q0(-2.0, 2.5), q_d(0.4, 1.3);
  planner::Case2Options o;
  const planner::Plan plan =
      planner::plan_to_posture(grid, arm, {}, fields::JointVector(q0), fields::JointVector(q_d), o);
  REQUIRE(plan.status == planner::PlanStatus::Reached);
  planner::OnlineOptions oo;
  oo.potential = o.potential;
  oo.tol_rad = o.tol_rad;
  auto op = Online2::create(grid, arm, oo);
  REQUIRE(op.ok());
  REQUIRE(op->set_target(q_d));
  Eigen::Vector2d q = q0;
  std::size_t k = 1;
  for (; k < plan.q.size(); ++k) {
    const auto s = op->step(q);
    REQUIRE(s.status == planner::OnlineStatus::Tracking);
    q = s.q_ref;
    REQUIRE((q - Eigen::Vector2d(plan.q[k])).norm() < 1e-12);
  }
  const auto s = op->step(q);
  CHECK(s.status == planner::OnlineStatus::Reached);
  CHECK(s.q_ref == q_d);
}

TEST_CASE("online Case 1 steps followed exactly reproduce the gradient flow") {
  const fields::PlanarArm2 arm;
  const auto grid = paper_grid(arm);
  const Eigen::Vector2d q0(2.0, 2.0);
  const planner::Plan plan = planner::plan_case1(grid, arm, {}, fields::JointVector(q0), {});
  REQUIRE(plan.status == planner::PlanStatus::Reached);
  auto op = Online2::create(grid, arm, {});
  REQUIRE(op.ok());
  Eigen::Vector2d q = q0;
  for (std::size_t k = 1; k < plan.q.size(); ++k) {
    const auto s = op->step(q);
    q = s.q_ref;
    REQUIRE((q - Eigen::Vector2d(plan.q[k])).norm() < 1e-12);
  }
  CHECK(op->step(q).status == planner::OnlineStatus::Reached);
}

TEST_CASE("online planner recovers from a human who lags and is pushed off") {
  const fields::PlanarArm2 arm;
  const auto grid = paper_grid(arm);
  auto op = Online2::create(grid, arm, {});
  REQUIRE(op.ok());
  const Eigen::Vector2d q_d(0.9, -0.5);
  REQUIRE(op->set_target(q_d));
  Eigen::Vector2d q(-1.5, -2.5);
  int ticks = 0;
  for (; ticks < 5000; ++ticks) {
    const auto s = op->step(q);
    if (s.status == planner::OnlineStatus::Reached) break;
    q += 0.6 * (s.q_ref - q);                           // follows 60 % of each reference step
    if (ticks == 100) q += Eigen::Vector2d(0.3, -0.2);  // a disturbance
  }
  CHECK(ticks < 5000);
  CHECK((q - q_d).norm() <= 1e-3 + 1e-12);
}

TEST_CASE("online planner bad input") {
  const fields::PlanarArm2 arm;
  const auto grid = paper_grid(arm);
  planner::OnlineOptions bad;
  bad.potential.step = 0.0;
  CHECK_FALSE(Online2::create(grid, arm, bad).ok());
  CHECK_FALSE(Online2::create(runtime::Grid<2>{}, arm, {}).ok());
  auto op = Online2::create(grid, arm, {});
  REQUIRE(op.ok());
  CHECK_FALSE(op->set_target(Eigen::Vector2d(std::nan(""), 0.0)));
  CHECK_FALSE(op->has_target());
  REQUIRE(op->set_target(Eigen::Vector2d(0.5, 0.5)));
  const auto good = op->step(Eigen::Vector2d(0.0, 0.0));
  const auto nan = op->step(Eigen::Vector2d(std::nan(""), 0.0));
  CHECK(nan.status == planner::OnlineStatus::InvalidInput);
  CHECK(nan.q_ref == good.q_ref);
  CHECK(nan.q_ref.allFinite());
}

TEST_CASE("online planner clamps a measured posture outside the limits, and says so") {
  // A human may exceed the model's joint limits slightly: the step still gives a reference,
  // from the clamped posture, and flags the clamp.
  const fields::PlanarArm2 arm;
  const auto grid = paper_grid(arm);
  auto op = Online2::create(grid, arm, {});
  REQUIRE(op.ok());
  REQUIRE(op->set_target(Eigen::Vector2d(0.5, 0.5)));
  const double hi = arm.info().upper[1];
  const auto out = op->step(Eigen::Vector2d(0.0, hi + 0.05));
  const auto edge = op->step(Eigen::Vector2d(0.0, hi));
  CHECK(out.clamped);
  CHECK_FALSE(edge.clamped);
  CHECK(out.status == planner::OnlineStatus::Tracking);
  // Exactly the step from the limit itself (the generator advanced once in between, so
  // compare with a fresh planner).
  auto fresh = Online2::create(grid, arm, {});
  REQUIRE(fresh->set_target(Eigen::Vector2d(0.5, 0.5)));
  const auto from_edge = fresh->step(Eigen::Vector2d(0.0, hi));
  CHECK(out.q_ref == from_edge.q_ref);
  CHECK(out.f_e == from_edge.f_e);
  CHECK(out.distance == from_edge.distance);
}
