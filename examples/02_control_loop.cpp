// 02 control_loop: the skeleton of a 1 kHz controller that reads a CSEF every tick.
//
//   02_control_loop [TICKS]        (default 1000 ticks: one second)
//
// What a real-time loop needs from csef, and what this shows:
//   * the dimension fixed at compile time: a Grid<4> for the 4-DoF upper limb;
//   * everything that allocates or can fail done before the loop (here: baking the paper's
//     4-DoF field in memory; a controller would load a file, see 01_load_and_query);
//   * in the loop, only noexcept lookups that allocate nothing (counted below: the program
//     replaces operator new and checks that the loop never calls it);
//   * the status of every lookup checked, with a defined reaction to each.
// The "robot" here just moves the human posture q down the field's gradient, which is what
// a guidance controller does through the human (paper section IV-A, Case 1).
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <numbers>
#include <thread>

#include "csef/baker/bake_csef.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/fields/presets.hpp"
#include "csef/runtime/grid.hpp"

// The counting operator new is this program's own short copy, not the tests' csef_alloc_counter
// library: an example links only what an outside project gets from find_package(csef), so it
// stays a standalone program a reader can copy.
namespace {
std::atomic<long> g_allocations{0};  // every operator new of the program
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

int main(int argc, char** argv) {
  const long ticks = argc > 1 ? std::atol(argv[1]) : 1000;
  if (ticks < 1) return std::fprintf(stderr, "usage: 02_control_loop [TICKS >= 1]\n"), 2;
  using csef::runtime::Grid;
  using csef::runtime::Status;

  // ---- start-up (may allocate, may fail): the paper's 4-DoF field on a 15^4 grid over
  // the joint limits (q_opt = (0, 0, 0, pi/6), w = (1, 1, 1, 2), section V-B).
  constexpr double pi = std::numbers::pi;
  csef::fields::JointVector lower(4), upper(4);  // the paper's joint limits (rad)
  lower << -pi / 18, -pi / 3, -pi / 3, -pi / 2;
  upper << 17 * pi / 18, 17 * pi / 18, pi / 2, pi / 3;
  auto spec = csef::baker::make_grid(lower, upper, {15, 15, 15, 15});
  if (!spec) return std::fprintf(stderr, "%s\n", spec.error().c_str()), 1;
  csef::baker::BakeOptions options;
  options.quiet = true;
  auto baked = csef::baker::bake_csef(csef::fields::paper_upper_limb4_csef(), *spec, options);
  if (!baked) return std::fprintf(stderr, "%s\n", baked.error().c_str()), 1;
  const std::array<csef::runtime::Axis, 4> axes = {spec->axes[0], spec->axes[1], spec->axes[2],
                                                   spec->axes[3]};
  auto grid = Grid<4>::create(axes, baked->values, baked->gradients);
  if (!grid) return std::fprintf(stderr, "%s\n", grid.error().c_str()), 1;

  // ---- the loop state: fixed-size Eigen types only, created before the loop.
  Grid<4>::Point q(1.2, 0.9, -0.6, -1.2);  // current human posture (rad)
  const double gain = 0.5;                 // guidance speed: dq = -gain * grad f_e (1/s)
  const double dt = 0.001;                 // s, one tick at 1 kHz
  const double f_start = grid->sample(q).value;
  long not_ok = 0;
  std::chrono::nanoseconds worst{0};
  const long allocations_before = g_allocations.load();

  auto next = std::chrono::steady_clock::now();
  for (long tick = 0; tick < ticks; ++tick) {
    next += std::chrono::microseconds(1000);
    const auto t0 = std::chrono::steady_clock::now();

    // Read the field: value (weighted rad) and gradient, noexcept, no allocation.
    const csef::runtime::Sample<4> s = grid->sample(q);
    Grid<4>::Point dq = Grid<4>::Point::Zero();
    switch (s.status) {
      case Status::Ok:
        dq = -gain * s.gradient;
        break;
      case Status::OutOfBounds:   // beyond the joint limits: the clamped gradient still
        dq = -gain * s.gradient;  // points back toward Omega; note it and go on
        ++not_ok;
        break;
      default:  // InvalidInput (NaN posture), NotLoaded: hold still this tick
        ++not_ok;
        break;
    }
    q += dq * dt;  // the "robot": integrate the commanded joint velocity

    const auto used = std::chrono::steady_clock::now() - t0;
    if (used > worst) worst = std::chrono::duration_cast<std::chrono::nanoseconds>(used);
    std::this_thread::sleep_until(next);  // a real controller: the robot's 1 kHz callback
  }
  const long loop_allocations = g_allocations.load() - allocations_before;

  const double f_end = grid->sample(q).value;
  std::printf(
      "%ld ticks: f_e %.4f -> %.4f, %ld lookups not ok, %ld allocations in the loop, "
      "worst tick %lld ns\n",
      ticks, f_start, f_end, not_ok, loop_allocations, static_cast<long long>(worst.count()));
  // The guidance must lower f_e, every lookup be inside the grid, the loop never allocate.
  if (!(f_end < f_start) || not_ok != 0 || loop_allocations != 0) return 1;
  std::printf("control loop OK\n");
  return 0;
}
