// Plan status names and the minimum-jerk time parametrisation.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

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

TEST_CASE("status names are stable and distinct") {
  CHECK(std::string(planner::to_string(planner::PlanStatus::Reached)) == "reached");
  CHECK(std::string(planner::to_string(planner::PlanStatus::MaxIterations)) == "max_iterations");
  CHECK(std::string(planner::to_string(planner::PlanStatus::BranchJump)) == "branch_jump");
  CHECK(std::string(planner::to_string(planner::PlanStatus::NoPath)) == "no_path");
}

namespace {
Plan straight(int n, double length) {
  Plan p;
  for (int k = 0; k < n; ++k) {
    fields::JointVector q(2);
    q << length * k / (n - 1) * 0.6, length * k / (n - 1) * 0.8;
    p.q.push_back(q);
  }
  return p;
}
}  // namespace

TEST_CASE("time parametrisation: duration, speed limit and min-jerk shape") {
  Plan p = straight(201, 2.0);
  planner::TimingOptions o;
  o.max_joint_speed = 0.5;
  REQUIRE(planner::time_parametrise(p, o));
  REQUIRE(p.time.size() == p.q.size());
  const double T = 1.875 * 2.0 / 0.5;
  CHECK(p.time.front() == 0.0);
  CHECK(p.time.back() == Approx(T).epsilon(1e-14));
  double peak = 0.0;
  for (std::size_t k = 1; k < p.time.size(); ++k) {
    REQUIRE(p.time[k] > p.time[k - 1]);
    peak = std::max(peak, (p.q[k] - p.q[k - 1]).norm() / (p.time[k] - p.time[k - 1]));
  }
  // The chord speed of a 1 cm sample of the quintic stays below its peak 0.5 rad/s and
  // comes within 0.1 % of it.
  CHECK(peak <= 0.5);
  CHECK(peak > 0.4995);
  // The midpoint of the path is passed at T/2 (the profile is symmetric).
  CHECK(p.time[100] == Approx(T / 2).epsilon(1e-12));
}

TEST_CASE("time stamps from arc lengths match the plan rule") {
  Plan p = straight(11, 1.5);
  REQUIRE(planner::time_parametrise(p, {}));
  std::vector<double> s;
  for (std::size_t k = 0; k < p.q.size(); ++k) s.push_back((p.q[k] - p.q[0]).norm());
  const std::vector<double> t = planner::time_stamps(s, {});
  REQUIRE(t.size() == p.time.size());
  for (std::size_t k = 0; k < t.size(); ++k) CHECK(t[k] == Approx(p.time[k]).margin(1e-12));
  CHECK(planner::time_stamps({0.0, 1.0, 0.5}, {}).empty());  // arc length must not decrease
}

TEST_CASE("time parametrisation edge cases") {
  Plan p = straight(5, 1.0);
  CHECK_FALSE(planner::time_parametrise(p, {0.0, 0.0}));
  CHECK(p.time.empty());
  CHECK_FALSE(planner::time_parametrise(p, {std::nan(""), 0.0}));
  planner::TimingOptions slow{1.0, 10.0};
  REQUIRE(planner::time_parametrise(p, slow));
  CHECK(p.time.back() == 10.0);
  Plan still = straight(3, 0.0);
  REQUIRE(planner::time_parametrise(still, {}));
  CHECK(still.time == std::vector<double>{0.0, 0.0, 0.0});
  Plan empty;
  CHECK(planner::time_parametrise(empty, {}));
  CHECK(empty.time.empty());
}
