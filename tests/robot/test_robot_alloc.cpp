// The real-time calls of csef::robot allocate nothing: the test links csef_alloc_counter
// (tests/support/alloc_counter.hpp), which replaces every global operator new/delete with a
// counting one, so this is an executable of its own, and none may run inside the counted
// window.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "csef/fields/presets.hpp"
#include "csef/robot/ergonomic_controller.hpp"
#include "csef/robot/object_frame.hpp"
#include "planner_test_util.hpp"
#include "robot_test_util.hpp"

using namespace csef;

namespace {
template <class Body>
long allocations_during(Body&& body) {
  const test::AllocationCounter counter;
  body();
  return counter.allocations();
}
}  // namespace

TEST_CASE("robot alloc: the allocation counter counts") {
  CHECK(allocations_during([] { delete new int(3); }) == 1);
}

TEST_CASE("robot alloc: impedance, ergonomic controller and references allocate nothing") {
  const fields::UpperLimb4 arm4;
  const auto grid4 = test::sample_grid<4>(fields::paper_upper_limb4_csef(), arm4.info().lower,
                                          arm4.info().upper, 9);
  const fields::PlanarArm2 arm2;
  const auto grid2 =
      test::sample_grid<2>(fields::paper_planar2_csef(), arm2.info().lower, arm2.info().upper, 41);
  auto c4 = robot::ErgonomicController<fields::UpperLimb4>::create(grid4, arm4, {});
  auto c2 = robot::ErgonomicController<fields::PlanarArm2>::create(grid2, arm2, {});
  REQUIRE(c4.ok());
  REQUIRE(c2.ok());
  auto bare = robot::CartesianImpedanceController::create({});
  REQUIRE(bare.ok());
  std::mt19937_64 rng(9);
  const robot::Matrix7d M = test::random_spd(rng);
  auto objects = robot::ObjectFrameReference::create(
      Eigen::Vector3d(0.3, -0.2, 1), Eigen::Vector3d(0.3, 0.2, 1),
      Eigen::Isometry3d(Eigen::Translation3d(0.6, -0.2, 1)),
      Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.2, 1)));
  REQUIRE(objects.ok());
  double sink = 0.0;
  const long n = allocations_during([&] {
    robot::PandaState s = test::panda_state(test::ready_posture());
    Eigen::Vector4d q4(0.4, 0.8, -0.3, -0.6);
    Eigen::Vector2d q2(-1.0, 1.5);
    c4->start(s, q4);
    c2->start(s, q2);
    bare->start(s);
    c4->set_human_target(Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
    for (int i = 0; i < 3000; ++i) {
      s.has_mass = (i % 2) == 0;
      s.mass = M;
      s.dq.setConstant(1e-3 * (i % 7));
      const auto o4 = c4->update(s, q4);
      const auto o2 = c2->update(s, q2);
      const auto ob = bare->update(s);
      q4 = o4.step.q_ref;
      q2 = o2.step.q_ref;
      const auto pair = objects->reference(Eigen::Vector3d(0.3, -0.2, 1.0 + 1e-4 * i),
                                           Eigen::Vector3d(0.3, 0.2 + 1e-4 * i, 1));
      sink += o4.control.tau.sum() + o2.control.tau.sum() + ob.tau.sum() + pair.left.position.sum();
    }
    s.q[0] = std::nan("");
    sink += c4->update(s, Eigen::Vector4d::Constant(std::nan(""))).control.tau.sum();
  });
  CHECK(n == 0);
  CHECK(std::isfinite(sink));
}
