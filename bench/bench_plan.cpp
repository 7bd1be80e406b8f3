// bench_plan: time per plan of the CSEF planners on baked fields, side by side in one run:
//   * 2-DoF Case 2 (the paper's arm and field, 181 x 181 bake, cubic Hermite lookups) on the
//     four cases of Fig. 5 (configs/table1_2dof.ini) and on N seeded random start/target
//     pairs, with the target posture from the exact solver and from a baked q* layer
//     (2 cm voxels), and the TSEF A* baseline on the same 2 cm TSEF; the random pairs also
//     with the former 0.01 rad step, side by side (what the 0.02 rad default saves);
//   * 4-DoF Case 2 (33^4 bake) on N random reachable targets;
//   * the online step (2-DoF and 4-DoF), and one runtime lookup for scale.
// Median of repeats per case; prints, never fails. Usage: bench_plan [random_cases] [repeats]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <vector>

#include "csef/baker/bake_csef.hpp"
#include "csef/baker/bake_tsef.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/tsef_presets.hpp"
#include "csef/planner/case2.hpp"
#include "csef/planner/metrics.hpp"
#include "csef/planner/online.hpp"
#include "csef/planner/tsef_planner.hpp"

using namespace csef;

namespace {

constexpr double kPi = std::numbers::pi;

template <int D>
runtime::Grid<D> bake(const fields::CsefDefinition& def, const fields::ModelInfo& info, int n) {
  auto spec = baker::make_grid(info.lower, info.upper, std::vector<int>(D, n));
  baker::BakeOptions o;
  o.quiet = true;
  auto b = baker::bake_csef(def, *spec, o);
  std::array<runtime::Axis, D> axes;
  for (int a = 0; a < D; ++a) axes[a] = spec->axes[a];
  auto g = runtime::Grid<D>::create(axes, std::move(b->values), std::move(b->gradients));
  (void)g->set_interpolation(runtime::Interpolation::CubicHermite);
  return std::move(*g);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

struct Case2d {
  const char* label;
  Eigen::Vector2d q0;
  Eigen::Vector2d p;
};

}  // namespace

int main(int argc, char** argv) {
  const int n_random = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 25;

  // ---- 2-DoF
  const fields::TsefDefinition def2 = fields::paper_planar2_tsef();
  const fields::TsefSolver ik2(def2);
  const auto& arm2 = std::get<fields::PlanarArm2>(def2.model);
  const runtime::Grid<2> grid2 = bake<2>(def2.field, arm2.info(), 181);
  auto tspec = baker::tsef_grid(def2, 0.02);
  baker::TsefBakeOptions to;
  to.quiet = true;
  auto tbake = baker::bake_tsef(def2, *tspec, to);
  if (!tbake) {
    std::printf("bench_plan: %s\n", tbake.error().c_str());
    return 0;
  }
  auto baked =
      planner::make_baked_q_star(std::array<runtime::Axis, 2>{tspec->axes[0], tspec->axes[1]},
                                 tbake->value, tbake->q_star, 2, def2.penalty);
  planner::TsefGraph graph{tspec->axes, 2, tbake->value, tbake->reachable, tbake->q_star};
  planner::AstarSearch search;

  // The four cases of Fig. 5 as in configs/table1_2dof.ini.
  const std::vector<Case2d> cases{
      {"a high-ergo to low-ergo", {kPi / 4, -kPi / 3}, {0.3839, 0.9093}},
      {"b near the singularity", {0.35, -0.25}, {1.6741, 0.6463}},
      {"c low-ergo to high-ergo", {-2.3, 1.9}, {1.2772, 1.1530}},
      {"d crossing the region", {kPi / 4 - 1.0, -kPi / 3 + 0.4}, {0.5417, 1.2425}},
  };
  std::printf("bench_plan: %d repeats per case (median), %d random cases\n", repeats, n_random);
  std::printf("2-DoF planar arm, CSEF 181 x 181 (Hermite), TSEF 2 cm voxels (%d x %d)\n",
              tspec->axes[0].count, tspec->axes[1].count);
  std::printf("  %-26s %8s %12s %12s %12s %10s\n", "case", "steps", "case2 [us]", "+baked q* [us]",
              "TSEF A* [us]", "A* status");
  const fields::CsefDefinition analytic2 = def2.field;
  for (const Case2d& c : cases) {
    const fields::JointVector q0 = c.q0;
    const fields::TaskVector p = c.p;
    planner::Plan plan = planner::plan_case2(grid2, ik2, q0, p);
    const double t_direct =
        planner::median_time(repeats, [&] { plan = planner::plan_case2(grid2, ik2, q0, p); });
    const double t_baked = planner::median_time(
        repeats, [&] { (void)planner::plan_case2(grid2, ik2, q0, p, {}, &*baked); });
    planner::Plan tp;
    const double t_tsef = planner::median_time(std::max(1, repeats / 5), [&] {
      tp = planner::plan_tsef(graph, search, arm2, Eigen::Vector2d::Zero(), c.q0, c.p);
    });
    const planner::PathMetrics m = planner::evaluate_path(plan, analytic2, arm2, {}, p);
    std::printf("  %-26s %8zu %12.1f %14.1f %12.1f %10s  [case2 %s, avg f_e %.4f]\n", c.label,
                plan.size(), t_direct * 1e6, t_baked * 1e6, t_tsef * 1e6,
                planner::to_string(tp.status), planner::to_string(plan.status), m.avg_f_e);
  }

  // Random start/target pairs: start uniform in Omega_0, target FK of a uniform posture.
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  std::vector<double> t2, t2b, t2_tsef, t2_fixed, n2, n2_fixed;
  // The same plans with the former 0.01 rad step, side by side (docs/planner.md, "Speed").
  planner::Case2Options fixed;
  fixed.potential.step = 0.01;
  int ok2 = 0, ok2_fixed = 0;
  for (int i = 0; i < n_random; ++i) {
    const Eigen::Vector2d q0v(u(rng), u(rng)), qt(u(rng), u(rng));
    const fields::JointVector q0 = q0v;
    const fields::TaskVector p = fields::TaskVector(arm2.fk(qt));
    planner::Plan plan;
    t2.push_back(planner::median_time(3, [&] { plan = planner::plan_case2(grid2, ik2, q0, p); }));
    t2b.push_back(planner::median_time(
        3, [&] { (void)planner::plan_case2(grid2, ik2, q0, p, {}, &*baked); }));
    planner::Plan fixed_plan;
    t2_fixed.push_back(planner::median_time(
        3, [&] { fixed_plan = planner::plan_case2(grid2, ik2, q0, p, fixed); }));
    n2.push_back(static_cast<double>(plan.size()));
    n2_fixed.push_back(static_cast<double>(fixed_plan.size()));
    ok2_fixed += fixed_plan.reached() ? 1 : 0;
    t2_tsef.push_back(planner::median_time(1, [&] {
      (void)planner::plan_tsef(graph, search, arm2, Eigen::Vector2d::Zero(), q0v, arm2.fk(qt));
    }));
    ok2 += plan.reached() ? 1 : 0;
  }
  std::printf(
      "  random (%d): case2 median %.1f us (p90 %.1f), +baked q* median %.1f us, "
      "TSEF A* median %.1f us; reached %d/%d\n",
      n_random, median(t2) * 1e6, percentile(t2, 0.9) * 1e6, median(t2b) * 1e6,
      median(t2_tsef) * 1e6, ok2, n_random);
  std::printf(
      "  random (%d), step 0.01 rad: case2 median %.1f us (p90 %.1f), reached %d/%d; "
      "median waypoints %.0f (step 0.02) vs %.0f (0.01); time ratio 0.02/0.01 %.2f\n",
      n_random, median(t2_fixed) * 1e6, percentile(t2_fixed, 0.9) * 1e6, ok2_fixed, n_random,
      median(n2), median(n2_fixed), median(t2) / median(t2_fixed));

  // ---- 4-DoF
  const fields::TsefDefinition def4 = fields::paper_upper_limb4_tsef();
  const fields::TsefSolver ik4(def4);
  const auto& arm4 = std::get<fields::UpperLimb4>(def4.model);
  const runtime::Grid<4> grid4 = bake<4>(def4.field, arm4.info(), 33);
  const Eigen::Vector4d lo4 = arm4.info().lower, hi4 = arm4.info().upper;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<double> t4, t4_ik;
  std::vector<double> steps4;
  int ok4 = 0;
  for (int i = 0; i < n_random; ++i) {
    Eigen::Vector4d q0v, qt;
    for (int j = 0; j < 4; ++j) {
      q0v[j] = lo4[j] + (hi4[j] - lo4[j]) * u01(rng);
      qt[j] = lo4[j] + (hi4[j] - lo4[j]) * u01(rng);
    }
    const fields::JointVector q0 = q0v;
    const fields::TaskVector p = fields::TaskVector(arm4.fk(qt));
    planner::Plan plan;
    t4.push_back(planner::median_time(3, [&] { plan = planner::plan_case2(grid4, ik4, q0, p); }));
    t4_ik.push_back(planner::median_time(3, [&] { (void)planner::target_posture(ik4, p); }));
    steps4.push_back(static_cast<double>(plan.size()));
    ok4 += plan.reached() ? 1 : 0;
  }
  std::printf("4-DoF upper limb, CSEF 33^4 (Hermite), %d random reachable targets\n", n_random);
  std::printf(
      "  case2 median %.1f us (p90 %.1f), of which target posture (TsefSolver) median "
      "%.1f us; median %.0f waypoints; reached %d/%d\n",
      median(t4) * 1e6, percentile(t4, 0.9) * 1e6, median(t4_ik) * 1e6, median(steps4), ok4,
      n_random);

  // ---- online step and one lookup
  constexpr int kTicks = 200000;
  auto op2 = planner::OnlinePlanner<fields::PlanarArm2>::create(grid2, arm2, {});
  auto op4 = planner::OnlinePlanner<fields::UpperLimb4>::create(grid4, arm4, {});
  op2->set_target(Eigen::Vector2d(0.9, -0.8));
  op4->set_target(Eigen::Vector4d(0.1, 0.2, 0.1, 0.6));
  double sink = 0.0;
  auto per_tick = [&](auto&& body) {
    std::vector<double> r;
    for (int rep = 0; rep < 5; ++rep) {
      const auto a = std::chrono::steady_clock::now();
      for (int i = 0; i < kTicks; ++i) body(i);
      r.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count() /
                  kTicks);
    }
    return median(r);
  };
  // The measured posture wanders (as a real human's would), so the planner keeps tracking.
  const double on2 = per_tick([&](int i) {
    const Eigen::Vector2d q(-2.0 + 1e-5 * (i % 1000), 2.0);
    sink += op2->step(q).q_ref[0];
  });
  const double on4 = per_tick([&](int i) {
    const Eigen::Vector4d q(1.0 + 1e-5 * (i % 1000), 1.2, -0.5, -1.0);
    sink += op4->step(q).q_ref[0];
  });
  const double lk2 = per_tick(
      [&](int i) { sink += grid2.sample(Eigen::Vector2d(-2.0 + 1e-5 * (i % 1000), 2.0)).value; });
  const double lk4 = per_tick([&](int i) {
    sink += grid4.sample(Eigen::Vector4d(1.0 + 1e-5 * (i % 1000), 1.2, -0.5, -1.0)).value;
  });
  std::printf("online step: 2-DoF %.1f ns, 4-DoF %.1f ns (one Hermite lookup: %.1f ns, %.1f ns)\n",
              on2 * 1e9, on4 * 1e9, lk2 * 1e9, lk4 * 1e9);
  std::printf(
      "targets: 2-DoF plan <= 50 us median, 4-DoF plan <= 200 us, online step <= 1 us"
      " (sink %g)\n",
      sink);
  return 0;
}
