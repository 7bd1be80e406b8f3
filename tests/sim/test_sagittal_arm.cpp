// The 2-DoF human: the planar arm's joints against the 4-DoF chain's sagittal postures
// (their hands agree through the plane's axes: x forward, y down), and a guidance trial on
// the paper's 2-DoF CSEF in which abduction and rotation stay locked.
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "csef/fields/models/planar2/presets.hpp"
#include "csef/sim/sagittal_arm.hpp"
#include "csef/sim/trial.hpp"
#include "planner_test_util.hpp"

using namespace csef;

namespace {
constexpr double kSagPi = std::numbers::pi;
}  // namespace

TEST_CASE("Sagittal arm: planar joints and the 4-DoF posture give the same hand", "[sim][planar]") {
  const fields::UpperLimb4 arm;
  const fields::PlanarArm2 planar = sim::sagittal_planar_arm(arm);
  CHECK(planar.l1() == arm.segments().upper_arm);
  CHECK(planar.l2() == arm.segments().forearm);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-kSagPi, kSagPi);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector2d p(u(rng), u(rng));
    const sim::Vector4 q = sim::limb_from_planar(p);
    CHECK(q(0) == 0.0);
    CHECK(q(2) == 0.0);
    CHECK((sim::planar_from_limb(q) - p).norm() < 1e-15);
    const Eigen::Vector2d h = planar.fk(p);
    CHECK((arm.fk(q) - Eigen::Vector3d(h.x(), 0.0, -h.y())).norm() < 1e-12);
  }
  // The limits are the images of the 4-DoF flexion and elbow limits (both maps reverse).
  const Eigen::Vector2d lo = planar.info().lower.head<2>(), hi = planar.info().upper.head<2>();
  CHECK(lo(0) == Approx(kSagPi / 2 - arm.info().upper(1)));
  CHECK(hi(0) == Approx(kSagPi / 2 - arm.info().lower(1)));
  CHECK(lo(1) == Approx(-arm.info().upper(3) - kSagPi / 2));
  CHECK(hi(1) == Approx(-arm.info().lower(3) - kSagPi / 2));
}

TEST_CASE("Guidance trial with the 2-DoF human on the paper's planar CSEF", "[sim][planar]") {
  const fields::UpperLimb4 arm;
  fields::JointVector lo(2), hi(2);
  lo << -kSagPi, -kSagPi;
  hi << kSagPi, kSagPi;
  const runtime::Grid<2> grid = test::sample_grid<2>(fields::paper_planar2_csef(), lo, hi, 61);
  sim::TrialSpec spec;
  spec.name = "planar";
  spec.arm = arm;
  spec.q_start = sim::limb_from_planar(Eigen::Vector2d(1.2, -1.2));
  spec.q_target = sim::limb_from_planar(Eigen::Vector2d(kSagPi / 4, -kSagPi / 3));
  spec.world_from_shoulder = Eigen::Isometry3d::Identity();
  spec.world_from_shoulder.translation() = Eigen::Vector3d(0.75, 0.05, 0.62);
  spec.world_from_shoulder.linear() =
      Eigen::AngleAxisd(kSagPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  spec.robot_seed << 0, -kSagPi / 4, 0, -3 * kSagPi / 4, 0, kSagPi / 2, kSagPi / 4;
  for (sim::Method m : {sim::Method::Csef, sim::Method::Ptp}) {
    auto r = sim::run_trial(grid, spec, m);
    REQUIRE(r.ok());
    const sim::TrialSummary& s = r->summary;
    INFO(sim::to_string(m) << ": " << s.plan_status << ", final " << s.final_hand_error);
    CHECK(s.ok);
    CHECK(s.plan_status == "reached");
    CHECK(s.final_hand_error < 0.01);
    // Abduction and rotation are locked: exactly 0 in every tick, in plan and execution.
    for (std::size_t k = 0; k < r->log.ticks(); ++k) {
      REQUIRE(r->log.q_human[k](0) == 0.0);
      REQUIRE(r->log.q_human[k](2) == 0.0);
      REQUIRE(r->log.q_planned[k](0) == 0.0);
    }
    // f_e is the planar field's: 0 inside the ball around q_opt, which the target is in.
    CHECK(r->log.f_e.back() < 1e-3);
  }
  CHECK_FALSE(sim::run_trial(grid, spec, sim::Method::CsefOnline).ok());
}
