// The like-for-like design of the trials against closed forms: uniform retiming of a plan
// under each rule, and the score's course (area, half time) of known score curves.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "csef/sim/trial_design.hpp"

using namespace csef;

namespace {

// A straight hand path of length L (m) on a minimum-jerk profile over T s, n + 1 points: peak
// speed 15 L / (8 T).
struct Line {
  std::vector<double> time;
  std::vector<Eigen::Vector3d> hand;
};
Line min_jerk_line(double L, double T, int n) {
  Line l;
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    l.time.push_back(s * T);
    l.hand.emplace_back(L * (10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s), 0, 0);
  }
  return l;
}

}  // namespace

TEST_CASE("Trial design: each timing rule rescales the plans uniformly", "[sim][design]") {
  const Line a = min_jerk_line(0.3, 1.2, 2000), b = min_jerk_line(0.1, 0.8, 2000);
  const std::vector<sim::HandPath> paths = {{&a.time, a.hand}, {&b.time, b.hand}};
  sim::TrialDesign d;
  // Duration: the longer plan lasts motion_time.
  d.motion_time = 3.0;
  sim::PlanTiming t = sim::plan_timing(paths, d);
  CHECK(t.scale == Approx(3.0 / 1.2).epsilon(1e-15));
  CHECK(t.duration == Approx(3.0).epsilon(1e-15));
  // HandSpeed: the fastest hand's peak speed, 15 L / (8 T) of line a, becomes the design's.
  d.timing = sim::Timing::HandSpeed;
  d.peak_hand_speed = 0.2;
  t = sim::plan_timing(paths, d);
  const double peak_a = 15.0 * 0.3 / (8.0 * 1.2);
  CHECK(t.scale == Approx(peak_a / 0.2).epsilon(1e-6));  // sampled: 2000 points, ~3e-7
  CHECK(t.duration == Approx(1.2 * peak_a / 0.2).epsilon(1e-6));
  // Planner: unchanged.
  d.timing = sim::Timing::Planner;
  t = sim::plan_timing(paths, d);
  CHECK(t.scale == 1.0);
  CHECK(t.duration == 1.2);
  // A plan that does not move: scale 1, motion_time under Duration.
  const std::vector<double> still_t = {0.0};
  const std::vector<sim::HandPath> still = {{&still_t, {Eigen::Vector3d(0.1, 0.2, 0.3)}}};
  d.timing = sim::Timing::Duration;
  t = sim::plan_timing(still, d);
  CHECK(t.scale == 1.0);
  CHECK(t.duration == 3.0);
  d.timing = sim::Timing::HandSpeed;
  CHECK(sim::plan_timing(still, d).duration == 0.0);
}

TEST_CASE("Trial design: timing names round-trip and unknown ones are refused", "[sim][design]") {
  for (sim::Timing t : {sim::Timing::Duration, sim::Timing::HandSpeed, sim::Timing::Planner})
    CHECK(sim::timing_from_string(sim::to_string(t)) == t);
  CHECK_FALSE(sim::timing_from_string("fast").has_value());
  CHECK(sim::timing_text(sim::TrialDesign{}) == "every plan lasts 2 s");
}

TEST_CASE("Score course: area and half time of a linear score ramp", "[sim][design]") {
  // The score falls linearly from 3 to 1 over 2 s, then holds: halfway (2) at t = 1 s; the
  // area over 3 s is 2 * (3 + 1) / 2 + 1 * 1 = 5 score s.
  sim::ScoreCourse c(3.0, 1.0);
  CHECK(c.threshold() == 2.0);
  const double dt = 1e-3;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * dt;
    c.add(t, dt, t < 2.0 ? 3.0 - t : 1.0);
  }
  CHECK(c.half_time() == Approx(1.0).margin(dt));
  CHECK(c.area() == Approx(5.0).margin(2 * dt));
  // A target that scores no lower than the start has no half time.
  sim::ScoreCourse flat(2.0, 2.0);
  flat.add(0.0, dt, 1.0);
  CHECK(std::isnan(flat.half_time()));
  CHECK(std::isnan(flat.threshold()));
  // A score that never gets halfway leaves it NaN.
  sim::ScoreCourse never(3.0, 1.0);
  for (int k = 0; k < 100; ++k) never.add(k * dt, dt, 2.5);
  CHECK(std::isnan(never.half_time()));
  CHECK(never.area() == Approx(0.25).epsilon(1e-12));
}
