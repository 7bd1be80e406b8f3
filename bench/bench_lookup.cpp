// bench_lookup: nanoseconds per value + gradient query of csef::runtime grids, next to two
// floors (lookup_passes.hpp): the lean floor (the cell index and the 2^D corner floats loaded
// and summed, nothing else) and the contract floor (the lean floor plus the runtime's own box
// test and local coordinates, which the query contract makes every query do). Two query streams per
// dimension: a coherent path (small steps, as a 1 kHz controller queries) and uniformly random
// points. Prints a table of medians. bench_lookup_heavy is the same program with the query loops
// compiled in a separate translation unit that holds other heavy code (lookup_heavy_tu.cpp).
//
//   bench_lookup [--reps N] [--queries N]
//
// Time is the thread's CPU time (CLOCK_THREAD_CPUTIME_ID), so that a pass preempted by
// another process on a shared machine is not charged for the time it waited.
// A benchmark, never a test: the numbers depend on the machine and its load.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <time.h>

#include "csef/runtime/grid.hpp"
#include "lookup_passes.hpp"

namespace csef::bench {
#if defined(CSEF_BENCH_HEAVY_TU)
// Compiled in lookup_heavy_tu.cpp.
CSEF_BENCH_LOOKUP_PASSES(extern, 2)
CSEF_BENCH_LOOKUP_PASSES(extern, 3)
CSEF_BENCH_LOOKUP_PASSES(extern, 4)
double heavy_code(double seed);
#endif
}  // namespace csef::bench

namespace {

using csef::runtime::Axis;
using csef::runtime::Grid;

// Results are accumulated here so the compiler cannot drop the work.
volatile double g_sink = 0.0;

struct Options {
  int reps = 51;
  std::size_t queries = 20000;  // a short pass is rarely preempted
};

// A smooth field and its gradient, evaluated at the nodes (the baker's job, done cheaply).
template <int D>
Grid<D> make_grid(int count) {
  std::array<Axis, D> axes;
  for (int k = 0; k < D; ++k) axes[k] = Axis{-1.0 - 0.1 * k, 1.5 + 0.2 * k, count};
  std::size_t n = 1;
  for (const Axis& a : axes) n *= static_cast<std::size_t>(a.count);
  std::vector<float> values(n), gradients(n * D);
  std::array<int, D> idx{};
  for (std::size_t i = 0; i < n; ++i) {
    double v = 0.0;
    for (int k = 0; k < D; ++k) {
      const double x = axes[k].node(idx[k]);
      v += std::sin(2.0 * x + k);
      gradients[i * D + k] = static_cast<float>(2.0 * std::cos(2.0 * x + k));
    }
    values[i] = static_cast<float>(v);
    for (int k = D - 1; k >= 0 && ++idx[k] == axes[k].count; --k) idx[k] = 0;
  }
  auto grid = Grid<D>::create(axes, std::move(values), std::move(gradients));
  if (!grid) {
    std::fprintf(stderr, "bench_lookup: %s\n", grid.error().c_str());
    std::exit(1);
  }
  return std::move(grid).value();
}

// Coherent path: every axis follows a slow sinusoid with its own period, so consecutive
// queries move by a small fraction of a cell (0.02 to 0.2 cells here) like a controller's.
template <int D>
std::vector<double> coherent_path(const Grid<D>& grid, std::size_t n) {
  std::vector<double> q(n * D);
  for (int k = 0; k < D; ++k) {
    const Axis& a = grid.axes()[k];
    const double centre = 0.5 * (a.min + a.max), amplitude = 0.45 * (a.max - a.min);
    const double omega = 2.0 * std::numbers::pi / (20000.0 + 3100.0 * k);
    for (std::size_t i = 0; i < n; ++i) {
      q[i * D + k] = centre + amplitude * std::sin(omega * static_cast<double>(i) + k);
    }
  }
  return q;
}

template <int D>
std::vector<double> random_points(const Grid<D>& grid, std::size_t n) {
  std::mt19937_64 rng(42 + D);
  std::vector<double> q(n * D);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < D; ++k) {
      const Axis& a = grid.axes()[k];
      q[i * D + k] = std::uniform_real_distribution<double>(a.min, a.max)(rng);
    }
  }
  return q;
}

// ns per query of one pass of `pass` over n queries.
double cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

template <class Pass>
double time_pass(std::size_t n, Pass&& pass) {
  const double t0 = cpu_ns();
  const double s = pass();
  const double t1 = cpu_ns();
  g_sink = g_sink + s;
  return (t1 - t0) / static_cast<double>(n);
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

template <int D>
void run(const Options& opt, int count) {
  Grid<D> grid = make_grid<D>(count);
  const csef::bench::LeanFloor<D> floor(grid);
  const csef::bench::ContractFloor<D> contract(grid);
  Grid<D> hermite = grid;
  if (!hermite.set_interpolation(csef::runtime::Interpolation::CubicHermite)) std::exit(1);
  const std::size_t n = opt.queries;
  for (const char* path : {"coherent", "random"}) {
    const std::vector<double> q =
        std::strcmp(path, "coherent") == 0 ? coherent_path<D>(grid, n) : random_points<D>(grid, n);
    auto floor_pass = [&] { return csef::bench::floor_pass<D>(floor, q.data(), n); };
    auto contract_pass = [&] { return csef::bench::contract_pass<D>(contract, q.data(), n); };
    auto linear_pass = [&] { return csef::bench::linear_pass<D>(grid, q.data(), n); };
    auto hermite_pass = [&] { return csef::bench::hermite_pass<D>(hermite, q.data(), n); };
    // Warm-up (pages in the data, trains the predictors), then the four variants take
    // turns within every repetition, so a burst of load from elsewhere on the machine hits
    // them alike; the median discards the disturbed repetitions.
    g_sink = g_sink + floor_pass() + contract_pass() + linear_pass() + hermite_pass();
    std::vector<double> t_floor, t_contract, t_linear, t_hermite;
    for (int r = 0; r < opt.reps; ++r) {
      t_floor.push_back(time_pass(n, floor_pass));
      t_contract.push_back(time_pass(n, contract_pass));
      t_linear.push_back(time_pass(n, linear_pass));
      t_hermite.push_back(time_pass(n, hermite_pass));
    }
    const double f = median(t_floor), c = median(t_contract), l = median(t_linear),
                 h = median(t_hermite);
    std::printf(
        "| %d | %d^%d | %-8s | %5.1f | %5.1f | %5.1f | %6.1f | %4.2f | %4.2f | %5.2f | %4.2f | "
        "%5.2f "
        "|\n",
        D, count, D, path, f, c, l, h, c / f, l / f, h / f, l / c, h / c);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--reps") {
      opt.reps = std::max(1, std::atoi(argv[i + 1]));
    } else if (flag == "--queries") {
      opt.queries = static_cast<std::size_t>(std::max(1, std::atoi(argv[i + 1])));
    } else {
      std::fprintf(stderr, "usage: bench_lookup [--reps N] [--queries N]\n");
      return 2;
    }
  }
#if defined(CSEF_BENCH_HEAVY_TU)
  g_sink = g_sink + csef::bench::heavy_code(0.5);
  const char* name = "bench_lookup_heavy (query loops in a separate, heavy translation unit)";
#else
  const char* name = "bench_lookup";
#endif
  std::printf("%s: median of %d passes of %zu queries; CPU ns per value+gradient query\n\n", name,
              opt.reps, opt.queries);
  std::printf(
      "| D | nodes | path | floor | contract | multilinear | hermite | contract/floor | ml/floor | "
      "hermite/floor | ml/contract | hermite/contract |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  run<2>(opt, 1000);
  run<3>(opt, 100);
  run<4>(opt, 32);
  std::printf("\n(sink %g)\n", static_cast<double>(g_sink));
  return 0;
}
