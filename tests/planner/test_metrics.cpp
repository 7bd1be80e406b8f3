// Path metrics against hand computations on small paths.
#include <catch2/catch.hpp>

#include <cmath>

#include "csef/planner/metrics.hpp"
#include "planner_test_util.hpp"

using namespace csef;

namespace {

// Point region at the origin with w = (1, 1): f_e(q) = |q|.
fields::CsefDefinition origin() {
  fields::CsefDefinition d;
  d.region = fields::Region::point(test::joints2(0.0, 0.0));
  d.weights = test::joints2(1.0, 1.0);
  return d;
}

}  // namespace

TEST_CASE("metrics of a three-waypoint planar path by hand") {
  // Arm l1 = 1, l2 = 1: FK(0, 0) = (2, 0), FK(pi/2, 0) = (0, 2), FK(pi/2, pi/2) = (-1, 1).
  const fields::PlanarArm2 arm(1.0, 1.0);
  planner::Plan p;
  p.status = planner::PlanStatus::Reached;
  p.q = {test::joints2(0.0, 0.0), test::joints2(M_PI / 2, 0.0), test::joints2(M_PI / 2, M_PI / 2)};
  const fields::TaskVector p0 = test::task2(0.5, -0.5);
  const auto m = planner::evaluate_path(p, origin(), arm, p0, test::task2(-0.5, 0.5), {});
  CHECK(m.waypoints == 3);
  CHECK(m.avg_f_e == Approx((0.0 + M_PI / 2 + M_PI / 2 * std::sqrt(2.0)) / 3).epsilon(1e-14));
  CHECK(m.max_f_e == Approx(M_PI / 2 * std::sqrt(2.0)).epsilon(1e-14));
  CHECK(m.cartesian_length == Approx(2 * std::sqrt(2.0) + std::sqrt(2.0)).epsilon(1e-14));
  CHECK(m.joint_length == Approx(M_PI).epsilon(1e-14));
  CHECK(m.max_joint_step == Approx(M_PI / 2).epsilon(1e-14));
  CHECK(m.final_error_m < 1e-14);
  // Steps of pi/2 rad exceed the default jump threshold of 0.5 rad.
  CHECK(m.branch_jumps == 2);
  CHECK_FALSE(m.success);
  planner::MetricTolerances loose;
  loose.jump_rad = 2.0;
  const auto m2 = planner::evaluate_path(p, origin(), arm, p0, test::task2(-0.5, 0.5), loose);
  CHECK(m2.branch_jumps == 0);
  CHECK(m2.within_limits);
  CHECK(m2.reached);
  CHECK(m2.success);
  SECTION("a flagged jump counts") {
    p.branch_jumps = {1};
    CHECK(
        planner::evaluate_path(p, origin(), arm, p0, test::task2(-0.5, 0.5), loose).branch_jumps ==
        1);
  }
  SECTION("a missed target") {
    const auto m3 = planner::evaluate_path(p, origin(), arm, p0, test::task2(-0.5, 0.6), loose);
    CHECK(m3.final_error_m == Approx(0.1).epsilon(1e-12));
    CHECK_FALSE(m3.success);
  }
  SECTION("outside the joint limits") {
    p.q.push_back(test::joints2(M_PI / 2, M_PI + 0.01));
    CHECK_FALSE(planner::evaluate_path(p, origin(), arm, p0, {}, loose).within_limits);
  }
  SECTION("a failed planner is no success even at the target") {
    p.status = planner::PlanStatus::MaxIterations;
    CHECK_FALSE(
        planner::evaluate_path(p, origin(), arm, p0, test::task2(-0.5, 0.5), loose).success);
  }
}

TEST_CASE("metrics of empty and NaN plans are zero and unsuccessful") {
  const fields::PlanarArm2 arm;
  planner::Plan p;
  p.status = planner::PlanStatus::Reached;
  auto m = planner::evaluate_path(p, origin(), arm, {}, {}, {});
  CHECK(m.waypoints == 0);
  CHECK_FALSE(m.success);
  p.q = {test::joints2(0.0, std::nan(""))};
  m = planner::evaluate_path(p, origin(), arm, {}, {}, {});
  CHECK(m.waypoints == 0);
  CHECK(m.avg_f_e == 0.0);
  CHECK_FALSE(m.success);
}

TEST_CASE("median_time returns the middle sample") {
  int calls = 0;
  const double t = planner::median_time(5, [&] { ++calls; });
  CHECK(calls == 5);
  CHECK(t >= 0.0);
}
