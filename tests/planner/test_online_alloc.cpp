// OnlinePlanner::step allocates nothing: csef_alloc_counter replaces every global operator
// new/delete by a counting one (so this is an executable of its own, like
// tests/runtime/test_alloc_free.cpp) and none may run while step() is called. No assertions
// inside the counted window.
#include <cmath>

#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "csef/fields/presets.hpp"
#include "csef/planner/online.hpp"
#include "planner_test_util.hpp"

using namespace csef;

namespace {
template <class Body>
long allocations_during(Body&& body) {
  return test::count_allocations(std::forward<Body>(body)).allocations;
}
}  // namespace

TEST_CASE("the allocation counter counts") {
  CHECK(allocations_during([] { delete new int(3); }) == 1);
}

TEST_CASE("online step allocates nothing, both models, both modes") {
  const fields::PlanarArm2 arm2;
  const auto grid2 =
      test::sample_grid<2>(fields::paper_planar2_csef(), arm2.info().lower, arm2.info().upper, 61);
  const fields::UpperLimb4 arm4;
  const auto grid4 = test::sample_grid<4>(fields::paper_upper_limb4_csef(), arm4.info().lower,
                                          arm4.info().upper, 9);
  auto op2 = planner::OnlinePlanner<fields::PlanarArm2>::create(grid2, arm2, {});
  auto op4 = planner::OnlinePlanner<fields::UpperLimb4>::create(grid4, arm4, {});
  REQUIRE(op2.ok());
  REQUIRE(op4.ok());
  double sink = 0.0;
  const long n = allocations_during([&] {
    Eigen::Vector2d q2(-2.0, 2.0);
    Eigen::Vector4d q4(0.5, 1.0, -0.5, -1.0);
    for (int mode = 0; mode < 2; ++mode) {
      if (mode == 1) {
        op2->set_target(Eigen::Vector2d(0.5, 0.5));
        op4->set_target(Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
      }
      for (int i = 0; i < 3000; ++i) {
        q2 = op2->step(q2).q_ref;
        q4 = op4->step(q4).q_ref;
      }
      sink += op2->step(Eigen::Vector2d(std::nan(""), 0.0)).q_ref[0];
      sink += q2.sum() + q4.sum();
    }
  });
  CHECK(n == 0);
  CHECK(std::isfinite(sink));
}
