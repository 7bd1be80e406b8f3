// Case 1 gradient flow against the closed form on a ball field: the flow is the W-metric
// straight line from q0 to the ball, so its W-metric length is |W (q0 - q_opt)| - eps.
#include <catch2/catch.hpp>

#include <cmath>

#include "csef/planner/case1.hpp"
#include "planner_test_util.hpp"

using namespace csef;

namespace {

// A ball with unequal weights, so that measuring in the wrong metric fails the test.
fields::CsefDefinition ball() {
  fields::CsefDefinition d;
  fields::JointVector c(2), w(2);
  c << 0.7, -0.9;
  w << 1.0, 2.0;
  d.region = fields::Region::ball(c, 0.3);
  d.weights = w;
  return d;
}

double w_length(const planner::Plan& p, const fields::JointVector& w) {
  double l = 0.0;
  for (std::size_t k = 1; k < p.q.size(); ++k) l += w.cwiseProduct(p.q[k] - p.q[k - 1]).norm();
  return l;
}

}  // namespace

TEST_CASE("case 1 path length on the ball field is the W-metric closed form") {
  const fields::CsefDefinition def = ball();
  const fields::PlanarArm2 arm;
  // h = 8.7 mrad: fine enough that the Hermite error in the cells straddling the ball's
  // boundary (where f_e has its kink) bends the path by < 1 mm (measured 0.7); at h = 17 mrad by 5
  // mm.
  const auto grid = test::sample_grid<2>(def, arm.info().lower, arm.info().upper, 721);
  planner::Case1Options o;
  o.weights = def.weights;
  o.step = 0.01;
  o.tolerance = 1e-3;
  for (const auto& q0v :
       {Eigen::Vector2d(-2.0, 1.5), Eigen::Vector2d(2.5, 2.0), Eigen::Vector2d(0.0, -2.8)}) {
    const fields::JointVector q0 = q0v;
    const planner::Plan p = planner::plan_case1(grid, arm, {}, q0, o);
    REQUIRE(p.status == planner::PlanStatus::Reached);
    const double closed = def.weights.cwiseProduct(q0 - def.region.center).norm() - 0.3;
    CHECK(std::abs(w_length(p, def.weights) - closed) <= o.step);
    // In the Euclidean metric the length differs by far more than a step: the check above
    // measures in the metric the claim is about.
    CHECK(std::abs((p.q.back() - q0).norm() - closed) > 10 * o.step);
    // Every waypoint lies on the W-metric segment from q0 to the closest ball point.
    const Eigen::Vector2d u0 = def.weights.cwiseProduct(q0);
    const Eigen::Vector2d uc = def.weights.cwiseProduct(def.region.center);
    const Eigen::Vector2d dir = (uc - u0).normalized();
    double off = 0.0;
    for (const auto& q : p.q) {
      const Eigen::Vector2d r = def.weights.cwiseProduct(q) - u0;
      off = std::max(off, (r - r.dot(dir) * dir).norm());
    }
    CHECK(off < 1e-3);
    CHECK(p.f_e.back() <= o.tolerance);
    CHECK(p.hand.size() == p.q.size());
    CHECK((p.hand.back() - fields::TaskVector(arm.fk(p.q.back()))).norm() < 1e-12);
  }
}

TEST_CASE("case 1 bad input gets a status and no NaN path") {
  const fields::CsefDefinition def = ball();
  const fields::PlanarArm2 arm;
  const auto grid = test::sample_grid<2>(def, arm.info().lower, arm.info().upper, 41);
  fields::JointVector q0(2);
  q0 << 1.0, 1.0;
  planner::Case1Options o;
  SECTION("NaN posture") {
    fields::JointVector bad = q0;
    bad[1] = std::nan("");
    const auto p = planner::plan_case1(grid, arm, {}, bad, o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
    CHECK(p.q.empty());
    CHECK(p.message.find("q0") != std::string::npos);
  }
  SECTION("a start outside the joint limits is rejected, not clamped") {
    fields::JointVector out = q0;
    out[1] = 3.5;  // q2 in [-pi, pi]
    const auto p = planner::plan_case1(grid, arm, {}, out, o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
    CHECK(p.q.empty());
    INFO(p.message);
    CHECK(p.message.find("joint 2 (q2) = 3.5 rad is outside its limits [-3.14159, 3.14159]") !=
          std::string::npos);
  }
  SECTION("zero step") {
    o.step = 0.0;
    const auto p = planner::plan_case1(grid, arm, {}, q0, o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
    CHECK(p.message.find("step") != std::string::npos);
  }
  SECTION("empty grid") {
    const auto p = planner::plan_case1(runtime::Grid<2>{}, arm, {}, q0, o);
    CHECK(p.status == planner::PlanStatus::InvalidInput);
  }
  SECTION("iteration cap") {
    o.max_iterations = 3;
    const auto p = planner::plan_case1(grid, arm, {}, q0, o);
    CHECK(p.status == planner::PlanStatus::MaxIterations);
    CHECK(p.q.size() == 4);
    CHECK(test::all_finite(p));
  }
}

TEST_CASE("case 1 on the upper limb: W-metric length to a 4-D ball") {
  const fields::UpperLimb4 arm;
  fields::CsefDefinition def;
  fields::JointVector c(4), w(4);
  c << 0.3, 0.5, 0.1, 0.5;
  w << 1.0, 1.0, 1.0, 2.0;
  def.region = fields::Region::ball(c, 0.4);
  def.weights = w;
  const auto grid = test::sample_grid<4>(def, arm.info().lower, arm.info().upper, 33);
  planner::Case1Options o;
  o.weights = w;
  fields::JointVector q0(4);
  q0 << 2.0, 2.2, -0.9, -1.2;
  const planner::Plan p = planner::plan_case1(grid, arm, {}, q0, o);
  REQUIRE(p.status == planner::PlanStatus::Reached);
  const double closed = w.cwiseProduct(q0 - c).norm() - 0.4;
  // Exact lower bound: f_e is 1-Lipschitz in the W metric, so no path from q0 to q_end is
  // W-shorter than f_e(q0) - f_e(q_end) (analytic). Upper bound: on this coarse grid
  // (h ~ 0.1 rad) the Hermite gradient bends the flow, 0.76 % longer (measured), so 1 %.
  const double f_end = fields::evaluate(def, p.q.back()).value;
  CHECK(f_end <= o.tolerance);
  CHECK(w_length(p, w) >= closed - f_end - 1e-12);
  CHECK(w_length(p, w) <= 1.01 * closed);
  CHECK(p.hand.back().size() == 3);
}
