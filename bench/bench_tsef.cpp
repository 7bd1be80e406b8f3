// bench_tsef: bakes the default 4-DoF TSEF (right arm of a 1.75 m subject, 1 cm voxels over
// the reach box) with 1 and 2 threads, and compares one baked lookup (runtime::AnyGrid)
// with one online ergonomic IK projection (fields::TsefSolver::solve) of the same points
// (20000 points uniform in the reach ball).
// Prints; never fails. Usage: bench_tsef [spacing_m] [threads_max]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "csef/baker/bake_tsef.hpp"
#include "csef/fields/tsef_presets.hpp"
#include "csef/runtime/any_grid.hpp"

using namespace csef;

int main(int argc, char** argv) {
  const double spacing = argc > 1 ? std::atof(argv[1]) : 0.01;
  const int max_threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const fields::TsefDefinition def = fields::paper_upper_limb4_tsef();
  auto grid = baker::tsef_grid(def, spacing);
  if (!grid) {
    std::printf("bench_tsef: %s\n", grid.error().c_str());
    return 0;
  }
  std::printf(
      "bench_tsef: upper_limb4 right, H = 1.75 m, %.3f m voxels, grid %d x %d x %d = %llu\n",
      spacing, grid->axes[0].count, grid->axes[1].count, grid->axes[2].count,
      static_cast<unsigned long long>(grid->node_count()));
  double t1 = 0.0;
  baker::TsefBake last;
  for (int threads = 1; threads <= max_threads; threads *= 2) {
    baker::TsefBakeOptions o;
    o.threads = threads;
    o.quiet = true;
    auto b = baker::bake_tsef(def, *grid, o);
    if (!b) {
      std::printf("bake failed: %s\n", b.error().c_str());
      return 0;
    }
    const double s = b->stats.seconds;
    if (threads == 1) t1 = s;
    std::printf(
        "  threads %d: %.2f s, %.0f voxels/s, speedup %.2f, reachable %llu, "
        "limit-active %llu, max |FK - p| %.2e m\n",
        threads, s, static_cast<double>(b->stats.voxels) / s, t1 / s,
        static_cast<unsigned long long>(b->stats.reachable_voxels),
        static_cast<unsigned long long>(b->stats.limit_active_voxels), b->stats.max_fk_error);
    last = std::move(b.value());
  }
  std::printf("  branch-count histogram:");
  for (int k = 0; k < baker::kBranchHistogramBins; ++k)
    std::printf(" %d:%llu", k, static_cast<unsigned long long>(last.stats.branch_histogram[k]));
  std::printf("\n");

  // Lookup vs projection at the same random points inside the reach box.
  auto any = runtime::AnyGrid::create(last.grid.axes, last.value, last.gradient);
  if (!any) {
    std::printf("AnyGrid: %s\n", any.error().c_str());
    return 0;
  }
  const fields::TsefSolver solver(def);
  std::mt19937_64 rng(7);
  // Uniform in the reach ball |p| < 0.6755 m (outside it the projection exits at once, so
  // box points would flatter it); about 3/4 of these points are reachable.
  std::uniform_real_distribution<double> u(-0.6755, 0.6755);
  const int n = 20000;
  std::vector<double> pts;
  while (pts.size() < 3 * static_cast<std::size_t>(n)) {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z >= 0.6755 * 0.6755) continue;
    pts.insert(pts.end(), {x, y, z});
  }
  double sink = 0.0;
  auto t = std::chrono::steady_clock::now();
  for (int rep = 0; rep < 50; ++rep) {
    for (int i = 0; i < n; ++i) {
      double v = 0.0, g[3];
      (void)any->sample(&pts[3 * static_cast<std::size_t>(i)], &v, g);
      sink += v + g[0];
    }
  }
  const double lookup_ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t).count() /
      (50.0 * n);
  t = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    const double* q = &pts[3 * static_cast<std::size_t>(i)];
    fields::TaskVector p(3);
    p << q[0], q[1], q[2];
    const fields::TsefSample s = solver.solve(p);
    sink += s.value + s.gradient[0];
  }
  const double solve_ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t).count() / n;
  std::printf(
      "  baked lookup (AnyGrid value + gradient): %.1f ns; online IK projection: %.1f us;"
      " projection / lookup = %.0f  (checksum %.3g)\n",
      lookup_ns, solve_ns * 1e-3, solve_ns / lookup_ns, sink);
  return 0;
}
