// Plan status names and the minimum-jerk time parametrisation.
#include <catch2/catch.hpp>

#include "csef/planner/plan.hpp"

using namespace csef;
using planner::Plan;

TEST_CASE("min-jerk phase boundary conditions and inverse") {
  CHECK(planner::min_jerk_phase(0.0) == 0.0);
  CHECK(planner::min_jerk_phase(1.0) == Approx(1.0).margin(1e-15));
  CHECK(planner::min_jerk_phase(0.5) == Approx(0.5).margin(1e-15));
  for (double s : {0.01, 0.2, 0.5, 0.77, 0.999}) {
    CHECK(planner::min_jerk_phase(planner::min_jerk_phase_inverse(s)) == Approx(s).margin(1e-14));
  }
}
