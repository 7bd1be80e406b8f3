// Bimanual planning: the coupling | |p_r - p_l| - d_task | < eps holds at every waypoint,
// both hands end at their targets, and swapped or inconsistent inputs are clear errors.
#include <catch2/catch.hpp>

#include <random>

#include "csef/fields/tsef_presets.hpp"
#include "csef/planner/bimanual.hpp"
#include "csef/planner/detail/step_qp.hpp"
#include "planner_test_util.hpp"

using namespace csef;

namespace {

fields::TsefDefinition arm_def(fields::Side side, double y) {
  fields::TsefDefinition d = fields::paper_upper_limb4_tsef(side);
  d.p0 = Eigen::Vector3d(0.0, y, 0.0);
  return d;
}

struct Setup {
  fields::TsefSolver left{arm_def(fields::Side::Left, 0.2)};
  fields::TsefSolver right{arm_def(fields::Side::Right, -0.2)};
  const fields::UpperLimb4& larm = std::get<fields::UpperLimb4>(left.definition().model);
  const fields::UpperLimb4& rarm = std::get<fields::UpperLimb4>(right.definition().model);
  runtime::Grid<4> lgrid =
      test::sample_grid<4>(left.definition().field, larm.info().lower, larm.info().upper, 17);
  runtime::Grid<4> rgrid =
      test::sample_grid<4>(right.definition().field, rarm.info().lower, rarm.info().upper, 17);
  Eigen::Vector3d hand_l(const Eigen::Vector4d& q) const {
    return Eigen::Vector3d(left.definition().p0) + larm.fk(q);
  }
  Eigen::Vector3d hand_r(const Eigen::Vector4d& q) const {
    return Eigen::Vector3d(right.definition().p0) + rarm.fk(q);
  }
};

}  // namespace

TEST_CASE("bimanual coupling holds at every waypoint and both hands reach their targets") {
  const Setup s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector4d q0_l(0.3, 0.6, 0.1, -0.9), q0_r(0.5, 0.4, -0.2, -0.7);
  const double d = (s.hand_r(q0_r) - s.hand_l(q0_l)).norm();
  int planned = 0;
  for (int c = 0; c < 40 && planned < 3; ++c) {
    // A reachable right target, and a left one at distance d from it that the left arm
    // reaches too.
    const Eigen::Vector4d qt_r(0.4 + 0.3 * u(rng), 0.7 + 0.3 * u(rng), 0.3 * u(rng),
                               -0.6 + 0.3 * u(rng));
    const Eigen::Vector3d p_r = s.hand_r(qt_r);
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), 1.0 + u(rng), u(rng)).normalized();
    const Eigen::Vector3d p_l = p_r + d * dir;
    if (!s.left.solve(fields::TaskVector(p_l)).reachable()) continue;
    const planner::BimanualPlan bp = planner::plan_bimanual(
        s.lgrid, s.left, s.rgrid, s.right, fields::JointVector(q0_l), fields::JointVector(q0_r),
        fields::TaskVector(p_l), fields::TaskVector(p_r), {});
    INFO(bp.message);
    REQUIRE(bp.status == planner::PlanStatus::Reached);
    REQUIRE(bp.left.size() == bp.right.size());
    REQUIRE(bp.coupling_error.size() == bp.left.size());
    REQUIRE(bp.left.size() > 10);
    double worst = 0.0;
    for (std::size_t k = 0; k < bp.left.size(); ++k) {
      // Recomputed here from the joint paths, not taken from the planner's record.
      const double e =
          std::abs((s.hand_r(bp.right.q[k]) - s.hand_l(bp.left.q[k])).norm() - bp.d_task);
      worst = std::max(worst, e);
    }
    CHECK(worst < 1e-4);  // the planner projects to eps / 10
    CHECK(bp.d_task == Approx(d).epsilon(1e-14));
    CHECK((s.hand_l(bp.left.q.back()) - p_l).norm() <= 1e-4);
    CHECK((s.hand_r(bp.right.q.back()) - p_r).norm() <= 1e-4);
    REQUIRE(bp.left.time.size() == bp.left.size());
    CHECK(bp.left.time == bp.right.time);
    CHECK(bp.left.time.back() > 0.0);
    CHECK(test::all_finite(bp.left));
    CHECK(test::all_finite(bp.right));
    ++planned;
  }
  CHECK(planned == 3);
}

TEST_CASE("bimanual bad input is a clear error") {
  const Setup s;
  const Eigen::Vector4d q0_l(0.3, 0.6, 0.1, -0.9), q0_r(0.5, 0.4, -0.2, -0.7);
  const fields::TaskVector p_l = fields::TaskVector(s.hand_l(q0_l));
  const fields::TaskVector p_r = fields::TaskVector(s.hand_r(q0_r));
  SECTION("left and right swapped") {
    const auto bp =
        planner::plan_bimanual(s.rgrid, s.right, s.lgrid, s.left, fields::JointVector(q0_l),
                               fields::JointVector(q0_r), p_l, p_r, {});
    CHECK(bp.status == planner::PlanStatus::InvalidInput);
    CHECK(bp.message.find("swapped") != std::string::npos);
    CHECK(bp.left.q.empty());
  }
  SECTION("targets inconsistent with the grasp distance") {
    fields::TaskVector far = p_l;
    far[0] += 0.05;
    const auto bp =
        planner::plan_bimanual(s.lgrid, s.left, s.rgrid, s.right, fields::JointVector(q0_l),
                               fields::JointVector(q0_r), far, p_r, {});
    CHECK(bp.status == planner::PlanStatus::Infeasible);
    CHECK(bp.message.find("d_task") != std::string::npos);
  }
  SECTION("a start that violates an explicit d_task") {
    planner::BimanualOptions o;
    o.d_task = 0.01;
    const auto bp =
        planner::plan_bimanual(s.lgrid, s.left, s.rgrid, s.right, fields::JointVector(q0_l),
                               fields::JointVector(q0_r), p_l, p_r, o);
    CHECK(bp.status == planner::PlanStatus::InvalidInput);
    CHECK(bp.message.find("coupling") != std::string::npos);
  }
  SECTION("a start outside the joint limits is rejected, not clamped") {
    fields::JointVector out = q0_r;
    out[3] = s.rarm.info().upper[3] + 0.1;
    const auto bp = planner::plan_bimanual(s.lgrid, s.left, s.rgrid, s.right,
                                           fields::JointVector(q0_l), out, p_l, p_r, {});
    CHECK(bp.status == planner::PlanStatus::InvalidInput);
    CHECK(bp.left.q.empty());
    INFO(bp.message);
    CHECK(bp.message.find("right start posture: joint 4") != std::string::npos);
    CHECK(bp.message.find("is outside its limits") != std::string::npos);
  }
  SECTION("NaN posture") {
    fields::JointVector bad = q0_l;
    bad[2] = std::nan("");
    const auto bp = planner::plan_bimanual(s.lgrid, s.left, s.rgrid, s.right, bad,
                                           fields::JointVector(q0_r), p_l, p_r, {});
    CHECK(bp.status == planner::PlanStatus::InvalidInput);
  }
}

TEST_CASE("bimanual coupling and joint limits hold together on a narrowed range") {
  // The right arm's q1 range is cut to start at its start posture's q1, towards which the
  // field (q_opt has q1 = 0) pushes it, and the target has q1 there too: every waypoint
  // must respect the bound and the coupling at once.
  fields::TsefDefinition rdef = arm_def(fields::Side::Right, -0.2);
  auto& rarm = std::get<fields::UpperLimb4>(rdef.model);
  Eigen::Vector4d lo = rarm.info().lower, hi = rarm.info().upper;
  lo[0] = 0.5;
  rarm.set_limits(lo, hi);
  const fields::TsefSolver right(rdef);
  const fields::TsefSolver left(arm_def(fields::Side::Left, 0.2));
  const auto& larm = std::get<fields::UpperLimb4>(left.definition().model);
  const auto rgrid = test::sample_grid<4>(rdef.field, lo, hi, 17);
  const auto lgrid =
      test::sample_grid<4>(left.definition().field, larm.info().lower, larm.info().upper, 17);
  const Eigen::Vector4d q0_l(0.3, 0.6, 0.1, -0.9), q0_r(0.5, 0.4, -0.2, -0.7);
  const Eigen::Vector3d p0_l(0.0, 0.2, 0.0), p0_r(0.0, -0.2, 0.0);
  const double d = ((p0_r + rarm.fk(q0_r)) - (p0_l + larm.fk(q0_l))).norm();
  // Targets: the right hand where q1 sits at its new limit, the left one d away from it.
  const Eigen::Vector3d p_r = p0_r + rarm.fk(Eigen::Vector4d(0.5, 0.9, 0.2, -0.5));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int planned = 0;
  for (int c = 0; c < 40 && planned < 2; ++c) {
    const Eigen::Vector3d p_l =
        p_r + d * Eigen::Vector3d(u(rng), 1.0 + u(rng), u(rng)).normalized();
    if (!left.solve(fields::TaskVector(p_l)).reachable()) continue;
    const auto bp = planner::plan_bimanual(lgrid, left, rgrid, right, fields::JointVector(q0_l),
                                           fields::JointVector(q0_r), fields::TaskVector(p_l),
                                           fields::TaskVector(p_r), {});
    INFO(bp.message);
    REQUIRE(bp.status == planner::PlanStatus::Reached);
    double worst = 0.0, below = -1.0;
    for (std::size_t k = 0; k < bp.left.size(); ++k) {
      const Eigen::Vector4d ql = bp.left.q[k], qr = bp.right.q[k];
      worst = std::max(worst, std::abs(((p0_r + rarm.fk(qr)) - (p0_l + larm.fk(ql))).norm() - d));
      below = std::max(below, lo[0] - qr[0]);
    }
    CHECK(worst < 1e-4);
    CHECK(below <= 0.0);
    ++planned;
  }
  CHECK(planned == 2);
}

TEST_CASE("bimanual step QP against hand solutions") {
  using planner::detail::Vec8;
  const Vec8 du = Vec8::Constant(0.01);
  Vec8 a = Vec8::Zero();
  a[0] = 1.0;
  a[1] = 1.0;
  const double c = 0.05;
  Vec8 lo = Vec8::Constant(-1.0), hi = Vec8::Constant(1.0), d;
  SECTION("only the equality active: the KKT closed form") {
    // d = du - a (a . du + c) / |a|^2: d0 = d1 = 0.01 - 0.07 / 2 = -0.025.
    REQUIRE(planner::detail::coupled_step_qp(du, a, c, lo, hi, d));
    CHECK(d[0] == Approx(-0.025).margin(1e-15));
    CHECK(d[1] == Approx(-0.025).margin(1e-15));
    for (int i = 2; i < 8; ++i) CHECK(d[i] == 0.01);
  }
  SECTION("a bound active too") {
    // d0 >= -0.01 binds: then d0 = -0.01, d1 = -c - d0 = -0.04 (closest to du along the
    // remaining line), the untouched joints keep du.
    lo[0] = -0.01;
    REQUIRE(planner::detail::coupled_step_qp(du, a, c, lo, hi, d));
    CHECK(d[0] == Approx(-0.01).margin(1e-9));
    CHECK(d[1] == Approx(-0.04).margin(1e-9));
    for (int i = 2; i < 8; ++i) CHECK(d[i] == Approx(0.01).margin(1e-9));
    CHECK(std::abs(c + a.dot(d)) < 1e-9);
  }
  SECTION("infeasible: the bounds forbid the equality") {
    lo[0] = lo[1] = -0.01;  // a . d >= -0.02 > -c
    CHECK_FALSE(planner::detail::coupled_step_qp(du, a, c, lo, hi, d));
  }
  SECTION("a zero constraint gradient") {
    CHECK_FALSE(planner::detail::coupled_step_qp(du, Vec8::Zero(), c, lo, hi, d));
  }
}
