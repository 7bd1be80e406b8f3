// Benchmark of the exact weighted distance transforms on a 64^4 grid with weights
// (1, 1, 1, 2): the squared transform on 1 and 2 threads (median of several runs, and the
// speedup) and the sub-cell region distance. Prints; never fails.
//   bench_distance_transform [points_per_axis=64] [runs=5]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "csef/baker/distance_transform.hpp"
#include "csef/baker/distance_transform_region.hpp"
#include "csef/baker/grid_spec.hpp"

using namespace csef;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double wall = NAN;  ///< median wall time (s)
  double cpu = NAN;   ///< median process CPU time (s), all threads: tells a loaded machine
};                    ///< (wall >> cpu / threads) from a slow kernel

// Medians over `runs` calls of fn(); prepare() runs before each, untimed.
template <class Prepare, class Fn>
Timing time_median(int runs, Prepare&& prepare, Fn&& fn) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < runs; ++r) {
    prepare();
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    if (!fn()) return {};
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(cpu_seconds() - c0);
  }
  return {median(wall), median(cpu)};
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::max(2, std::atoi(argv[1])) : 64;
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const int d = 4;
  fields::JointVector lo(d), hi(d), w(d), c(d);
  lo << -1.5, -1.5, -1.5, -1.5;
  hi << 1.5, 1.5, 1.5, 1.5;
  w << 1, 1, 1, 2;
  c << 0.2, -0.1, 0.3, 0.05;
  auto grid = baker::make_grid(lo, hi, std::vector<int>(d, n));
  if (!grid) {
    std::printf("grid: %s\n", grid.error().c_str());
    return 0;
  }
  const std::uint64_t nodes = grid->node_count();
  const std::vector<double> weights(w.data(), w.data() + d);
  std::printf("grid %d^%d = %llu nodes, weights (1, 1, 1, 2), median of %d runs\n", n, d,
              static_cast<unsigned long long>(nodes), runs);

  // A sparse random source mask (0.1 % of the nodes): the worst case for the first pass,
  // and a realistic one for the later passes.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> mask(nodes, INFINITY);
  for (auto& v : mask)
    if (u(rng) < 1e-3) v = 0.0;

  Timing t[3];
  for (int threads : {1, 2}) {
    std::vector<double> f;
    t[threads] = time_median(
        runs, [&] { f = mask; },
        [&] {
          auto r = baker::squared_distance_transform(grid.value(), std::move(f), weights, threads);
          if (!r) std::printf("squared_distance_transform: %s\n", r.error().c_str());
          return r.ok();
        });
  }
  std::printf(
      "squared_distance_transform: 1 thread %.3f s (cpu %.3f s), 2 threads %.3f s "
      "(cpu %.3f s), speedup %.2f\n",
      t[1].wall, t[1].cpu, t[2].wall, t[2].cpu, t[1].wall / t[2].wall);

  // The region: a weighted ball, level = ||W (q - c)|| - 0.8 at every node.
  std::vector<double> level(nodes);
  std::vector<double> q(d);
  for (std::uint64_t i = 0; i < nodes; ++i) {
    grid->node(i, q.data());
    double r2 = 0;
    for (int k = 0; k < d; ++k) r2 += std::pow(w[k] * (q[k] - c[k]), 2);
    level[i] = std::sqrt(r2) - 0.8;
  }
  const int region_runs = std::max(1, runs / 2);
  for (int threads : {1, 2}) {
    for (bool signed_inside : {false, true}) {
      const Timing s = time_median(
          region_runs, [] {},
          [&] {
            auto r = baker::region_distance_field(grid.value(), level, w, signed_inside, threads);
            if (!r) std::printf("region_distance_field: %s\n", r.error().c_str());
            return r.ok();
          });
      std::printf("region_distance_field (%s): %d thread%s %.3f s (cpu %.3f s, median of %d)\n",
                  signed_inside ? "signed" : "unsigned", threads, threads == 1 ? "" : "s", s.wall,
                  s.cpu, region_runs);
    }
  }
  return 0;
}
