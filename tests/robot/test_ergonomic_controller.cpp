// The field-driven controller chains the online planner, the human model's FK, the contact
// mapping and the impedance law: each link checked against its own computation.
#include <cmath>

#include <catch2/catch.hpp>

#include "csef/fields/presets.hpp"
#include "csef/robot/ergonomic_controller.hpp"
#include "planner_test_util.hpp"
#include "robot_test_util.hpp"

using namespace csef;

namespace {
Eigen::Isometry3d shoulder_in_base() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.9, 0.3, 0.2));
  T.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));  // the human faces the robot
  return T;
}
}  // namespace

TEST_CASE("ergonomic controller: planner step -> hand FK -> contact mapping -> impedance") {
  const fields::UpperLimb4 arm;
  const auto grid =
      test::sample_grid<4>(fields::paper_upper_limb4_csef(), arm.info().lower, arm.info().upper, 9);
  robot::ErgonomicOptions o;
  o.mapping = robot::HandToRobot(shoulder_in_base(), Eigen::Isometry3d::Identity());
  auto c = robot::ErgonomicController<fields::UpperLimb4>::create(grid, arm, o);
  REQUIRE(c.ok());
  const robot::PandaState s = test::panda_state(test::ready_posture());
  const Eigen::Vector4d q_h(0.4, 0.8, -0.3, -0.6);
  c->start(s, q_h);
  REQUIRE(c->set_human_target(Eigen::Vector4d(0.1, 0.2, 0.3, 0.4)));
  const auto out = c->update(s, q_h);
  CHECK(out.step.status == planner::OnlineStatus::Tracking);
  CHECK((out.step.q_ref - q_h).norm() == Approx(o.online.potential.step).epsilon(1e-9));
  CHECK(out.step.f_e == Approx(grid.sample(q_h).value));
  CHECK((out.hand_reference - arm.fk(out.step.q_ref)).norm() < 1e-15);
  // Calibrated at the grasp: the EE moves as the hand does, turned into the base frame.
  const Eigen::Vector3d expected =
      s.O_T_EE.translation() + shoulder_in_base().linear() * (arm.fk(out.step.q_ref) - arm.fk(q_h));
  CHECK((out.robot_reference.position - expected).norm() < 1e-12);
  CHECK(out.robot_reference.orientation.angularDistance(Eigen::Quaterniond(s.O_T_EE.linear())) <
        1e-9);
  CHECK((c->impedance().commanded_target().position - expected).norm() < 1e-15);
  CHECK(out.control.status == robot::ControlStatus::Ramping);
  CHECK(out.control.tau.allFinite());

  // At the target posture the planner reports Reached and the reference is the current pose.
  REQUIRE(c->set_human_target(q_h));
  const auto at = c->update(s, q_h);
  CHECK(at.step.status == planner::OnlineStatus::Reached);
  CHECK((at.robot_reference.position - s.O_T_EE.translation()).norm() < 1e-12);

  // A non-finite human posture keeps the last end-effector reference.
  const auto bad = c->update(s, Eigen::Vector4d(std::nan(""), 0, 0, 0));
  CHECK(bad.step.status == planner::OnlineStatus::InvalidInput);
  CHECK((bad.robot_reference.position - at.robot_reference.position).norm() == 0.0);
  CHECK(bad.control.tau.allFinite());
}

TEST_CASE("ergonomic controller: a non-finite first posture keeps the start pose") {
  const fields::UpperLimb4 arm;
  const auto grid =
      test::sample_grid<4>(fields::paper_upper_limb4_csef(), arm.info().lower, arm.info().upper, 5);
  auto c = robot::ErgonomicController<fields::UpperLimb4>::create(grid, arm, {});
  REQUIRE(c.ok());
  const robot::PandaState s = test::panda_state(test::ready_posture());
  const Eigen::Vector4d nan4 = Eigen::Vector4d::Constant(std::nan(""));
  c->start(s, nan4);
  const auto out = c->update(s, nan4);
  CHECK(out.step.status == planner::OnlineStatus::InvalidInput);
  CHECK((out.robot_reference.position - s.O_T_EE.translation()).norm() < 1e-12);
  CHECK((c->impedance().commanded_target().position - s.O_T_EE.translation()).norm() < 1e-12);
}

TEST_CASE("ergonomic controller: the planar arm, a planner period, option errors") {
  const fields::PlanarArm2 arm;
  const auto grid =
      test::sample_grid<2>(fields::paper_planar2_csef(), arm.info().lower, arm.info().upper, 41);
  robot::ErgonomicOptions o;
  o.planner_period_ticks = 5;
  auto c = robot::ErgonomicController<fields::PlanarArm2>::create(grid, arm, o);
  REQUIRE(c.ok());
  const robot::PandaState s = test::panda_state(test::ready_posture());
  Eigen::Vector2d q(-1.0, 1.5);
  c->start(s, q);
  const auto first = c->update(s, q);  // Case 1 (no target): gradient flow
  CHECK(first.step.status == planner::OnlineStatus::Tracking);
  CHECK(first.hand_reference.size() == 2);
  CHECK(first.robot_reference.position.z() == Approx(s.O_T_EE.translation().z()).margin(1e-12));
  for (int i = 1; i < 5; ++i) {
    const auto out = c->update(s, Eigen::Vector2d(0.0, 0.0));
    CHECK(out.step.q_ref == first.step.q_ref);  // the planner waits for its tick
  }
  CHECK(c->update(s, Eigen::Vector2d(0.0, 0.0)).step.q_ref != first.step.q_ref);

  o.planner_period_ticks = 0;
  auto bad = robot::ErgonomicController<fields::PlanarArm2>::create(grid, arm, o);
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error(), Catch::Contains("planner_period_ticks"));
  o.planner_period_ticks = 1;
  o.impedance.filter = 0.0;
  auto bad2 = robot::ErgonomicController<fields::PlanarArm2>::create(grid, arm, o);
  CHECK_THAT(bad2.error(), Catch::Contains("filter"));
}

TEST_CASE("ergonomic controller: with a lead the reference runs ahead, at most max_lead_rad") {
  const fields::UpperLimb4 arm;
  const auto grid =
      test::sample_grid<4>(fields::paper_upper_limb4_csef(), arm.info().lower, arm.info().upper, 9);
  robot::ErgonomicOptions o;
  o.max_lead_rad = 0.05;
  auto c = robot::ErgonomicController<fields::UpperLimb4>::create(grid, arm, o);
  REQUIRE(c.ok());
  const robot::PandaState s = test::panda_state(test::ready_posture());
  const Eigen::Vector4d q_h(0.4, 0.8, -0.3, -0.6);  // the human does not move
  c->start(s, q_h);
  REQUIRE(c->set_human_target(Eigen::Vector4d(0.1, 0.2, 0.3, 0.4)));
  double lead = 0.0;
  for (int i = 0; i < 200; ++i) {
    const auto out = c->update(s, q_h);
    lead = (out.step.q_ref - q_h).norm();
    CHECK(lead <= o.max_lead_rad + o.online.potential.step + 1e-12);
  }
  CHECK(lead >= o.max_lead_rad - 1e-9);  // it got there: 50 steps of 1 mrad
  o.max_lead_rad = -1.0;
  auto bad = robot::ErgonomicController<fields::UpperLimb4>::create(grid, arm, o);
  CHECK_THAT(bad.error(), Catch::Contains("max_lead_rad"));
}
