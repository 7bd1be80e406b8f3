// Bake throughput of the joint-space CSEF (nodes per second) with 1 and 2 threads, side by
// side in one run: the paper's 4-DoF field (point region) with gradients, and an assessor
// region (RULA surrogate + distance transform) on the same grid. A benchmark, never a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "csef/baker/bake_csef.hpp"
#include "csef/baker/bake_region.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"

using namespace csef;

namespace {

template <class Fn>
double median_seconds(int reps, Fn&& fn) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 41;
  const fields::UpperLimb4 arm;
  auto grid = baker::make_grid(arm.info().lower, arm.info().upper, {n, n, n, n});
  if (!grid) return std::puts(grid.error().c_str()), 1;
  const double nodes = static_cast<double>(grid->node_count());
  std::printf("grid %d^4 = %.0f nodes\n", n, nodes);
  std::printf("%-40s %12s %12s %8s\n", "bake", "1 thread", "2 threads", "speedup");
  const auto csef = fields::paper_upper_limb4_csef();
  double t[2];
  for (int threads : {1, 2}) {
    baker::BakeOptions o;
    o.quiet = true;
    o.threads = threads;
    t[threads - 1] = median_seconds(5, [&] { (void)baker::bake_csef(csef, grid.value(), o); });
  }
  std::printf("%-40s %9.2f M/s %9.2f M/s %7.2fx\n", "analytic CSEF, value + gradient",
              nodes / t[0] / 1e6, nodes / t[1] / 1e6, t[0] / t[1]);
  for (int threads : {1, 2}) {
    baker::BakeOptions o;
    o.quiet = true;
    o.threads = threads;
    t[threads - 1] = median_seconds(3, [&] {
      (void)baker::bake_level_region(
          [&](const fields::JointVector& q) {
            auto s = fields::rula_surrogate(arm, q.head<4>());
            return s ? s->value - 2.5 : 0.0;
          },
          csef.weights, false, grid.value(), o);
    });
  }
  std::printf("%-40s %9.2f M/s %9.2f M/s %7.2fx\n", "RULA region (tau 2.5) + distance transform",
              nodes / t[0] / 1e6, nodes / t[1] / 1e6, t[0] / t[1]);
  return 0;
}
