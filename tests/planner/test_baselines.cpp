// The two baselines end to end on the paper's 2-DoF arm with fields baked in memory: the PTP
// line and the TSEF A* reach the target, flag branch jumps, and answer bad input with a
// status, never a crash or a NaN path.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "csef/baker/bake_csef.hpp"
#include "csef/baker/bake_tsef.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/tsef_presets.hpp"
#include "csef/planner/arm.hpp"
#include "csef/planner/closest_ik.hpp"
#include "csef/planner/ptp_planner.hpp"
#include "csef/planner/tsef_planner.hpp"
#include "planner_test_util.hpp"

using namespace csef;
using planner::PlanStatus;

namespace {

const runtime::Grid<2>& csef_grid() {
  static const runtime::Grid<2> grid = [] {
    const fields::PlanarArm2 arm;
    auto spec = baker::make_grid(arm.info().lower, arm.info().upper, {91, 91});
    baker::BakeOptions o;
    o.quiet = true;
    auto baked = baker::bake_csef(fields::paper_planar2_csef(), spec.value(), o);
    auto g =
        runtime::Grid<2>::create({spec->axes[0], spec->axes[1]}, baked->values, baked->gradients);
    return std::move(g.value());
  }();
  return grid;
}

const planner::TsefGraph& tsef_graph() {
  static const planner::TsefGraph graph = [] {
    const fields::TsefDefinition def = fields::paper_planar2_tsef();
    baker::TsefBakeOptions o;
    o.quiet = true;
    auto bake = baker::bake_tsef(def, baker::tsef_grid(def, 0.05).value(), o);
    planner::TsefGraph g;
    g.axes = bake->grid.axes;
    g.dof = bake->dof;
    g.value = bake->value;
    g.reachable = bake->reachable;
    g.q_star = bake->q_star;
    return g;
  }();
  return graph;
}

}  // namespace

TEST_CASE("PTP: a straight min-jerk hand line from FK(q0) to the target") {
  const fields::PlanarArm2 arm;
  const Eigen::Vector2d p0(0.0, 0.0), q0(0.2, 1.0), target(0.4, 1.2);
  planner::PtpOptions o;
  const planner::Plan p = planner::plan_ptp(csef_grid(), arm, p0, q0, target, o);
  REQUIRE(p.status == PlanStatus::Reached);
  REQUIRE(p.size() == 101);
  CHECK(p.q.front() == planner::to_joint_vector(q0));
  CHECK((p.hand.back() - planner::to_task_vector(target)).norm() < 1e-12);
  const Eigen::Vector2d x0 = arm.fk(q0), u = (target - x0).normalized();
  const double T = std::max(o.min_duration, 1.875 * (target - x0).norm() / o.max_hand_speed);
  CHECK(p.time.back() == Approx(T));
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d d = p.hand[k].head<2>() - x0;
    CHECK(std::abs(d.x() * u.y() - d.y() * u.x()) < 1e-12);  // on the line
    CHECK(p.f_e[k] == Approx(csef_grid().sample(p.q[k].head<2>()).value));
  }
  // Rest-to-rest: the first and last hand steps are far shorter than the middle one.
  const double first = (p.hand[1] - p.hand[0]).norm(), mid = (p.hand[51] - p.hand[50]).norm();
  CHECK(first < 1e-3 * mid);
  CHECK(p.branch_jumps.empty());
}

TEST_CASE("PTP: bad input is a status, never a crash or a NaN path") {
  const fields::PlanarArm2 arm;
  const Eigen::Vector2d p0(0, 0), q0(0.2, 1.0);
  auto plan = [&](Eigen::Vector2d q, Eigen::Vector2d t, planner::PtpOptions o = {}) {
    const planner::Plan p = planner::plan_ptp(csef_grid(), arm, p0, q, t, o);
    CHECK(test::all_finite(p));
    CHECK(!p.message.empty());
    return p.status;
  };
  CHECK(plan(Eigen::Vector2d(NAN, 0), {0.5, 0.5}) == PlanStatus::InvalidInput);
  CHECK(plan(q0, {INFINITY, 0.5}) == PlanStatus::InvalidInput);
  CHECK(plan(Eigen::Vector2d(4.0, 0), {0.5, 0.5}) == PlanStatus::InvalidInput);  // outside limits
  CHECK(plan(q0, {2.5, 0.0}) == PlanStatus::Unreachable);
  planner::PtpOptions zero;
  zero.waypoints = 1;
  CHECK(plan(q0, {0.5, 0.5}, zero) == PlanStatus::InvalidInput);
  zero = {};
  zero.max_hand_speed = 0.0;
  CHECK(plan(q0, {0.5, 0.5}, zero) == PlanStatus::InvalidInput);
  // Through the shoulder's dead zone |p| < l1 - l2 = 0.2 m: the line leaves the reach.
  const Eigen::Vector2d q_left = Eigen::Vector2d(std::numbers::pi - 0.3, 2.6);
  const Eigen::Vector2d across = -arm.fk(q_left);
  CHECK(plan(q_left, across) == PlanStatus::Unreachable);
}

TEST_CASE("TSEF A*: reaches the target over reachable voxels, postures from q*") {
  const fields::PlanarArm2 arm;
  const Eigen::Vector2d p0(0, 0);
  planner::AstarSearch search;
  // Start on q*'s branch near the ergonomic optimum and move to another comfortable point.
  const Eigen::Vector2d q0(std::numbers::pi / 4, -std::numbers::pi / 3);
  const Eigen::Vector2d target = arm.fk(Eigen::Vector2d(0.3, -1.3));
  const planner::Plan p = planner::plan_tsef(tsef_graph(), search, arm, p0, q0, target);
  REQUIRE(test::all_finite(p));
  REQUIRE(p.size() >= 3);
  CHECK((p.status == PlanStatus::Reached || p.status == PlanStatus::BranchJump));
  CHECK(p.q.front() == planner::to_joint_vector(q0));
  CHECK((p.hand.back() - planner::to_task_vector(target)).norm() < 1e-9);
  // Interior waypoints are voxel centres reached by their q* (to the bake's FK error).
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    const std::size_t v = tsef_graph().nearest(p.hand[k]);
    CHECK((tsef_graph().point(v) - p.hand[k]).norm() < 1e-6);
    CHECK(p.f_e[k] == tsef_graph().value[v]);
  }
  CHECK(p.time.size() == p.size());
  CHECK(p.iterations > 0);
}

TEST_CASE("TSEF A*: starting on the other elbow branch is flagged, not smoothed away") {
  const fields::PlanarArm2 arm;
  planner::AstarSearch search;
  // q2 > 0: the elbow-up twin of the optimum's branch; q* near it is on q2 < 0.
  const Eigen::Vector2d q_opt(std::numbers::pi / 4, -std::numbers::pi / 3);
  const Eigen::Vector2d t0 = arm.fk(q_opt);
  const auto twin = planner::closest_ik(arm, t0, Eigen::Vector2d(0.0, 1.0));
  REQUIRE(twin.branch == 0);
  const planner::Plan p = planner::plan_tsef(tsef_graph(), search, arm, {0, 0}, twin.q,
                                             arm.fk(Eigen::Vector2d(0.3, -1.3)));
  REQUIRE(p.status == PlanStatus::BranchJump);
  REQUIRE(!p.branch_jumps.empty());
  CHECK(p.branch_jumps.front() == 1);
  CHECK(p.q[1][1] < 0.0);  // the voxel's q*, on the other branch
}

TEST_CASE("TSEF A*: failures are statuses") {
  const fields::PlanarArm2 arm;
  planner::AstarSearch search;
  const Eigen::Vector2d q0(0.5, -0.8);
  auto run = [&](const planner::TsefGraph& g, Eigen::Vector2d q, Eigen::Vector2d t,
                 planner::TsefPlannerOptions o = {}) {
    const planner::Plan p = planner::plan_tsef(g, search, arm, {0, 0}, q, t, o);
    CHECK(test::all_finite(p));
    CHECK(!p.message.empty());
    return p.status;
  };
  CHECK(run(tsef_graph(), Eigen::Vector2d(NAN, 0), {1, 0.5}) == PlanStatus::InvalidInput);
  CHECK(run(tsef_graph(), q0, {3.0, 0.0}) == PlanStatus::Unreachable);
  planner::TsefPlannerOptions cap;
  cap.search.max_expansions = 2;
  CHECK(run(tsef_graph(), q0, arm.fk(Eigen::Vector2d(2.0, 1.0)), cap) == PlanStatus::MaxIterations);
  planner::TsefGraph bad = tsef_graph();
  bad.dof = 4;
  bad.q_star.resize(bad.q_star.size() * 2, 0.0f);  // a 4-DoF graph: mismatched files
  CHECK(run(bad, q0, {1, 0.5}) == PlanStatus::InvalidInput);
  bad = tsef_graph();
  bad.value.pop_back();
  CHECK(run(bad, q0, {1, 0.5}) == PlanStatus::InvalidInput);
  planner::TsefPlannerOptions zero;
  zero.jump_rad = 0.0;
  CHECK(run(tsef_graph(), q0, {1, 0.5}, zero) == PlanStatus::InvalidInput);
}

TEST_CASE("4-DoF: PTP follows the line and TSEF A* (26-connected) reaches the target") {
  const fields::UpperLimb4 arm;
  const runtime::Grid<4> grid = [&] {
    auto spec = baker::make_grid(arm.info().lower, arm.info().upper, {9, 9, 9, 9});
    baker::BakeOptions o;
    o.quiet = true;
    auto baked = baker::bake_csef(fields::paper_upper_limb4_csef(), spec.value(), o);
    auto g = runtime::Grid<4>::create({spec->axes[0], spec->axes[1], spec->axes[2], spec->axes[3]},
                                      baked->values, baked->gradients);
    return std::move(g.value());
  }();
  const fields::TsefDefinition def = fields::paper_upper_limb4_tsef();
  baker::TsefBakeOptions to;
  to.quiet = true;
  auto bake = baker::bake_tsef(def, baker::tsef_grid(def, 0.08).value(), to);
  REQUIRE(bake.ok());
  planner::TsefGraph g{bake->grid.axes, bake->dof, bake->value, bake->reachable, bake->q_star};
  REQUIRE(planner::validate(g).ok());

  const Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  const Eigen::Vector4d q0(0.2, 0.3, 0.1, 0.2);
  const Eigen::Vector3d target = arm.fk(Eigen::Vector4d(0.4, 0.9, 0.2, 0.5));
  const planner::Plan ptp = planner::plan_ptp(grid, arm, p0, q0, target);
  REQUIRE(ptp.status == PlanStatus::Reached);
  CHECK((ptp.hand.back() - planner::to_task_vector(target)).norm() < 1e-9);
  const Eigen::Vector3d x0 = arm.fk(q0), u = (target - x0).normalized();
  for (std::size_t k = 0; k < ptp.size(); ++k) {
    const Eigen::Vector3d d = ptp.hand[k].head<3>() - x0;
    CHECK((d - d.dot(u) * u).norm() < 1e-9);  // on the line, to the IK's reach tolerance
    for (int j = 0; j < 4; ++j)
      CHECK(
          (ptp.q[k][j] >= arm.info().lower[j] - 1e-9 && ptp.q[k][j] <= arm.info().upper[j] + 1e-9));
  }

  planner::AstarSearch search;
  const planner::Plan t = planner::plan_tsef(g, search, arm, p0, q0, target);
  REQUIRE(test::all_finite(t));
  REQUIRE((t.status == PlanStatus::Reached || t.status == PlanStatus::BranchJump));
  CHECK((t.hand.back() - planner::to_task_vector(target)).norm() < 1e-9);
  for (std::size_t k = 1; k < t.size(); ++k) {
    // Consecutive voxel waypoints are 26-neighbours (or the final target).
    if (k + 1 < t.size() && k > 1)
      CHECK((t.hand[k] - t.hand[k - 1]).cwiseAbs().maxCoeff() < 0.08 + 1e-6);
  }
  // A 2-D graph for the 4-DoF arm is refused: mismatched files.
  CHECK(planner::plan_tsef(tsef_graph(), search, arm, p0, q0, target).status ==
        PlanStatus::InvalidInput);
}
