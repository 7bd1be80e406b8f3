// A guidance trial end to end on a small analytic field: both methods plan from the same
// start to the same target, execute within the Panda's limits and reach the target.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "csef/fields/models/upper_limb4/presets.hpp"
#include "csef/fields/numbers.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/sim/arm26_muscles.hpp"
#include "csef/sim/trial.hpp"
#include "planner_test_util.hpp"

using namespace csef;

namespace {
using csef::fields::kPi;

sim::TrialSpec guidance_spec(const fields::UpperLimb4& arm) {
  sim::TrialSpec spec;
  spec.name = "test";
  spec.arm = arm;
  spec.q_start = sim::Vector4(0.4, 0.6, 0.2, -0.2);
  spec.q_target = sim::Vector4(0.0, 0.0, 0.0, kPi / 6);
  spec.world_from_shoulder = Eigen::Isometry3d::Identity();
  spec.world_from_shoulder.translation() = Eigen::Vector3d(0.85, 0.1, 0.75);
  spec.world_from_shoulder.linear() =
      Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  spec.robot_seed << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4;
  spec.online_timeout = 3.0;  // the online mode is checked for safety only (below)
  return spec;
}
}  // namespace

TEST_CASE("Guidance trial: CSEF and PTP plans executed in closed loop", "[sim][trial]") {
  const fields::UpperLimb4 arm;
  const runtime::Grid<4> grid =
      test::sample_grid<4>(fields::paper_upper_limb4_csef(), arm.info().lower, arm.info().upper, 9);
  const sim::TrialSpec spec = guidance_spec(arm);
  for (sim::Method m : {sim::Method::Csef, sim::Method::Ptp, sim::Method::CsefOnline}) {
    auto r = sim::run_trial(grid, spec, m);
    REQUIRE(r.ok());
    const sim::TrialSummary& s = r->summary;
    INFO(sim::to_string(m) << ": plan " << s.plan_status << " " << s.plan_duration << " s, f_e "
                           << s.mean_f_e << ", surrogate " << s.mean_surrogate << ", rmse "
                           << s.rmse.transpose() << ", force " << s.peak_force << " N, final "
                           << s.final_hand_error << " m, tau " << s.max_torque << ", rate "
                           << s.max_torque_rate << ", wall " << s.wall_time << " s for "
                           << s.sim_time << " s");
    CHECK(s.ok);
    CHECK(r->log.ticks() > 1000);
    CHECK(s.max_torque <= 87.0);
    CHECK(s.max_torque_rate <= 1000.0 * (1 + 1e-9));
    // The online mode leads the measured posture by at most max_lead, and the swivel the
    // robot does not hold rarely meets its joint-space tolerance within this 3 s run
    // (docs/simulation.md, section 4): only its safety is checked here.
    if (m == sim::Method::CsefOnline) continue;
    CHECK(s.plan_status == "reached");
    CHECK(r->plan.front() == spec.q_start);
    CHECK(s.final_hand_error < 0.02);
  }
}

TEST_CASE("Trial: muscle activation, the share outside Omega and the score's course, summarised over the scored window",
          "[sim][trial][muscles]") {
  const fields::UpperLimb4 arm;
  const runtime::Grid<4> grid =
      test::sample_grid<4>(fields::paper_upper_limb4_csef(), arm.info().lower, arm.info().upper, 9);
  const sim::TrialSpec spec = guidance_spec(arm);
  auto r = sim::run_trial(grid, spec, sim::Method::Ptp);
  REQUIRE(r.ok());
  const sim::TrialLog& log = r->log;
  const sim::ActivationSummary& a = r->summary.activation;
  REQUIRE(log.activation.size() == log.ticks());
  const int muscles = static_cast<int>(sim::kArm26MuscleNames.size());
  REQUIRE(a.mean_activation.size() == muscles);
  // Recomputed from the log: the time-mean and peak over the scored window (from the onset
  // through the motion and the hold, the window of the mean score), every tick 1 ms.
  const double dt = spec.plant.control_period;
  sim::MuscleVector mean = sim::MuscleVector::Zero(muscles), peak = mean;
  int in_window = 0, outside_omega = 0;
  double area = 0.0, half_time = NAN, score_sum = 0.0;
  const double s0 = fields::rula_surrogate(arm, spec.q_start)->value;
  const double s1 = fields::rula_surrogate(arm, spec.q_target)->value;
  REQUIRE(s1 < s0);
  for (std::size_t k = 0; k < log.ticks(); ++k) {
    REQUIRE(log.activation[k].size() == muscles);
    CHECK((log.activation[k].array() >= 0.0).all());
    CHECK((log.activation[k].array() <= 1.0).all());
    const double t_plan = log.time[k] - spec.start_delay;
    if (t_plan < 0.0) continue;
    area += dt * log.surrogate[k];
    score_sum += log.surrogate[k];
    if (std::isnan(half_time) && log.surrogate[k] <= 0.5 * (s0 + s1)) half_time = t_plan;
    mean += log.activation[k];
    peak = peak.cwiseMax(log.activation[k]);
    ++in_window;
    outside_omega += log.f_e[k] > 0.0;
  }
  REQUIRE(in_window > 100);
  // The window is the motion (the default design: every plan lasts 2 s) and the hold.
  CHECK(r->summary.plan_duration == Approx(2.0).epsilon(1e-12));
  CHECK(in_window == static_cast<int>(std::lround((2.0 + spec.hold_time) / dt)));
  CHECK(r->summary.score_area == Approx(area).epsilon(1e-12));
  CHECK(r->summary.mean_surrogate == Approx(score_sum / in_window).epsilon(1e-12));
  // Halfway from the start's score to the target's, or never (NaN: the passive follower's
  // swivel may end elsewhere).
  if (std::isnan(half_time))
    CHECK(std::isnan(r->summary.half_time));
  else
    CHECK(r->summary.half_time == half_time);
  CHECK(a.ticks + a.failed_ticks == in_window);
  CHECK(a.failed_ticks == 0);
  CHECK(a.duration == Approx(in_window * dt).epsilon(1e-12));
  for (int i = 0; i < muscles; ++i) {
    CHECK(a.mean_activation[i] == Approx(mean[i] / in_window).epsilon(1e-9).margin(1e-15));
    CHECK(a.peak_activation[i] == peak[i]);
  }
  // The share of the motion outside Omega, from the logged f_e of the same window.
  CHECK(r->summary.f_e_positive ==
        Approx(static_cast<double>(outside_omega) / in_window).epsilon(1e-12));
  CHECK(r->summary.f_e_positive > 0.0);  // the start is outside Omega
  // Holding the arm up takes the shoulder muscles: some activation is not zero.
  CHECK(a.mean_activation.maxCoeff() > 0.01);
}
