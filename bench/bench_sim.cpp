// bench_sim: the closed-loop simulation's real-time factor (simulated s per wall s), side by
// side in one run: the plant tick alone (robot; robot + human), the plant with the impedance
// controller in the loop, and a whole logged trial (planning, RULA scoring and logging
// included). The target is >= 20x faster than real time. Prints, never fails.
// Usage: bench_sim [seconds_simulated]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>

#include "csef/baker/bake_csef.hpp"
#include "csef/fields/models/upper_limb4/presets.hpp"
#include "csef/fields/rula_score.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/robot/cartesian_impedance.hpp"
#include "csef/sim/trial.hpp"

using namespace csef;

namespace {

constexpr double kPi = std::numbers::pi;
using Clock = std::chrono::steady_clock;

sim::Vector7 ready() {
  return (sim::Vector7() << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4).finished();
}

Eigen::Isometry3d shoulder() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.75, 0.05, 0.62);
  t.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

struct Factor {
  double wall = 0, cpu = 0;  // simulated s per wall s, per process CPU s
};

// Real-time factors of `ticks` control ticks of `body`. The CPU-time one is what a machine
// shared with other jobs would give if this process had a core to itself.
template <class F>
Factor factor(int ticks, F&& body) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  for (int k = 0; k < ticks; ++k) body();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return {ticks * 1e-3 / wall, ticks * 1e-3 / cpu};
}

// CPU microseconds per call of `body` (median of 5 batches of n calls).
template <class F>
double micros(int n, F&& body) {
  double best[5];
  for (double& b : best) {
    const std::clock_t c0 = std::clock();
    for (int k = 0; k < n; ++k) body();
    b = 1e6 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / n;
  }
  std::sort(best, best + 5);
  return best[2];
}

volatile double g_sink = 0.0;  // keeps the timed calls from being optimised away

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  const int ticks = static_cast<int>(seconds * 1000);
  const fields::UpperLimb4 arm;
  const sim::Vector4 q_h0(0.4, 0.6, 0.2, -0.2);

  auto make_plant = [&](bool with_human) {
    auto model = sim::PandaModel::create();
    std::optional<sim::HumanArm> human;
    sim::Vector7 q0 = ready();
    if (with_human) {
      sim::HumanArmOptions ho;
      ho.world_from_shoulder = shoulder();
      human = sim::HumanArm::create(arm, ho).value();
      Eigen::Isometry3d ee = model->ee_pose(q0);
      ee.translation() = human->hand_position(q_h0);
      q0 = *sim::panda_ik(*model, ee, q0);
    }
    return sim::CoupledPlant::create(std::move(*model), std::move(human), {}, q0, q_h0).value();
  };

  auto robot_only = make_plant(false);
  const Factor f_robot = factor(ticks, [&] { robot_only.tick(sim::Vector7::Zero()); });
  auto coupled = make_plant(true);
  const Factor f_coupled = factor(ticks, [&] { coupled.tick(sim::Vector7::Zero()); });
  auto loop = make_plant(true);
  auto ctrl = robot::CartesianImpedanceController::create({});
  ctrl->start(loop.panda_state());
  robot::CartesianPose target = ctrl->commanded_target();
  target.position.x() += 0.05;
  ctrl->set_target(target);
  const Factor f_loop = factor(ticks, [&] { loop.tick(ctrl->update(loop.panda_state()).tau); });

  // A whole guidance trial on a 17^4 bake of the paper's 4-DoF field.
  auto spec = baker::make_grid(arm.info().lower, arm.info().upper, std::vector<int>(4, 17));
  baker::BakeOptions bo;
  bo.quiet = true;
  auto baked = baker::bake_csef(fields::paper_upper_limb4_csef(), *spec, bo);
  std::array<runtime::Axis, 4> axes{spec->axes[0], spec->axes[1], spec->axes[2], spec->axes[3]};
  auto grid = runtime::Grid<4>::create(axes, std::move(baked->values), std::move(baked->gradients));
  sim::TrialSpec ts;
  ts.arm = arm;
  ts.q_start = q_h0;
  ts.q_target = sim::Vector4(0, 0, 0, kPi / 6);
  ts.world_from_shoulder = shoulder();
  ts.robot_seed = ready();
  Factor f_trial[2];
  for (sim::Method m : {sim::Method::Csef, sim::Method::Ptp}) {
    const std::clock_t c0 = std::clock();
    auto r = sim::run_trial(*grid, ts, m);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (r)
      f_trial[static_cast<int>(m)] = {r->summary.sim_time / r->summary.wall_time,
                                      r->summary.sim_time / cpu};
  }

  std::printf("closed-loop simulation, real-time factor (simulated s per s), %.1f s per row\n",
              seconds);
  std::printf("  %-34s %10s %10s\n", "", "wall", "CPU");
  auto row = [](const char* name, const Factor& f) {
    std::printf("  %-34s %9.1fx %9.1fx\n", name, f.wall, f.cpu);
  };
  row("plant, robot only", f_robot);
  row("plant, robot + human", f_coupled);
  row("+ impedance controller", f_loop);
  row("whole trial, CSEF plan (logged)", f_trial[0]);
  row("whole trial, PTP plan (logged)", f_trial[1]);
  std::printf("  target: >= 20x\n");

  // Where a tick's time goes: CPU microseconds per call, at a moving state.
  const sim::PandaModel& pm = loop.robot();
  const sim::HumanArm& hm = *loop.human();
  const sim::Vector7 q = loop.state().q, dq = sim::Vector7::Constant(0.3);
  const sim::Vector4 qh = loop.state().q_human, dqh = sim::Vector4::Constant(0.3);
  const int n = 2000;
  std::printf("\ncost per call (us, CPU, median of 5 x %d calls)\n", n);
  auto cost = [](const char* name, double us) { std::printf("  %-34s %9.2f\n", name, us); };
  cost("Panda M(q) (KDL)", micros(n, [&] { g_sink = g_sink + pm.mass(q)(0, 0); }));
  cost("Panda C(q, dq) dq (KDL)", micros(n, [&] { g_sink = g_sink + pm.coriolis(q, dq)(0); }));
  cost("Panda g(q) (KDL)", micros(n, [&] { g_sink = g_sink + pm.gravity(q)(0); }));
  cost("Panda O_T_EE (KDL)", micros(n, [&] { g_sink = g_sink + pm.ee_pose(q)(0, 3); }));
  cost("Panda zero Jacobian (KDL)",
       micros(n, [&] { g_sink = g_sink + pm.zero_jacobian(q)(0, 0); }));
  cost("human M(q) (KDL)", micros(n, [&] { g_sink = g_sink + hm.mass(qh)(0, 0); }));
  cost("human C dq (KDL)", micros(n, [&] { g_sink = g_sink + hm.coriolis(qh, dqh)(0); }));
  cost("human g (KDL)", micros(n, [&] { g_sink = g_sink + hm.gravity(qh)(0); }));
  cost("human hand + J, two solvers (KDL)",
       micros(n, [&] { g_sink = g_sink + hm.hand_position(qh)(0) + hm.hand_jacobian(qh)(0, 0); }));
  cost("human hand + J, one pass", micros(n, [&] {
         Eigen::Vector3d p;
         Eigen::Matrix<double, 3, 4> j;
         hm.hand_kinematics(qh, p, j);
         g_sink = g_sink + p(0) + j(0, 0);
       }));
  // A state's terms as the plant first computed them (every quantity from its own KDL solver,
  // g(q) included) against the shared passes it uses now.
  const double before = micros(n, [&] {
    g_sink = g_sink + pm.ee_pose(q)(0, 3) + pm.zero_jacobian(q)(0, 0) + pm.mass(q)(0, 0) +
             pm.coriolis(q, dq)(0) + pm.gravity(q)(0) + hm.hand_position(qh)(0) +
             hm.hand_jacobian(qh)(0, 0) + hm.mass(qh)(0, 0) + hm.coriolis(qh, dqh)(0) +
             hm.gravity(qh)(0);
  });
  const double now = micros(n, [&] {
    Eigen::Isometry3d ee;
    sim::Jacobian6x7 j;
    pm.ee_kinematics(q, ee, j);
    Eigen::Vector3d p;
    Eigen::Matrix<double, 3, 4> jh;
    hm.hand_kinematics(qh, p, jh);
    g_sink = g_sink + ee(0, 3) + j(0, 0) + pm.mass(q)(0, 0) + pm.coriolis(q, dq)(0) + p(0) +
             jh(0, 0) + hm.mass(qh)(0, 0) + hm.coriolis(qh, dqh)(0) + hm.gravity(qh)(0);
  });
  cost("a state's terms, separate solvers", before);
  cost("a state's terms, shared passes", now);
  std::printf("  %-34s %9.2fx\n", "  speed-up", before / now);
  cost("plant tick (robot + human)",
       micros(n, [&] { g_sink = g_sink + coupled.tick(sim::Vector7::Zero()).effort; }));
  const robot::PandaState ps = loop.panda_state();
  cost("impedance controller update",
       micros(n, [&] { g_sink = g_sink + ctrl->update(ps).tau(0); }));
  cost("RULA surrogate + grand score", micros(n, [&] {
         g_sink =
             g_sink + fields::rula_surrogate(arm, qh)->value + fields::rula_score(arm, qh)->score_c;
       }));
  cost("f_e lookup (17^4 grid)", micros(n, [&] { g_sink = g_sink + grid->sample(qh).value; }));
  return 0;
}
