// bench_lookup: nanoseconds per value + gradient query of csef::runtime grids, next to the
// floor: the same access pattern (cell index, 2^D corner loads, a sum) without any
// interpolation. Two query streams per dimension: a coherent path (small steps, as a 1 kHz
// controller queries) and uniformly random points. Prints a table of medians.
//
//   bench_lookup [--reps N] [--queries N]
//
// A benchmark, never a test: the numbers depend on the machine and its load.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "csef/runtime/grid.hpp"

namespace {

using csef::runtime::Axis;
using csef::runtime::Grid;
using csef::runtime::Sample;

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

// The floor: what any grid lookup must do at least. Cell index per axis (clamped,
// truncated), then the 2^D corner values loaded and summed. No interpolation, no gradient,
// no bounds or NaN handling, and inlined here rather than called through the library.
template <int D>
class Floor {
 public:
  explicit Floor(const Grid<D>& grid) : values_(grid.values().data()) {
    std::size_t stride = 1;
    for (int k = D - 1; k >= 0; --k) {
      const Axis& a = grid.axes()[k];
      min_[k] = a.min;
      inv_h_[k] = 1.0 / a.spacing();
      x_max_[k] = a.count - 1;
      last_[k] = a.count - 2;
      stride_[k] = stride;
      stride *= static_cast<std::size_t>(a.count);
    }
    for (int c = 0; c < (1 << D); ++c) {
      corner_[c] = 0;
      for (int k = 0; k < D; ++k) {
        if (c & (1 << k)) corner_[c] += stride_[k];
      }
    }
  }

  double operator()(const double* q) const noexcept {
    std::size_t node = 0;
    for (int k = 0; k < D; ++k) {
      const double x = std::min(std::max((q[k] - min_[k]) * inv_h_[k], 0.0), x_max_[k]);
      node += static_cast<std::size_t>(std::min(static_cast<int>(x), last_[k])) * stride_[k];
    }
    const float* p = values_ + node;
    double sum = 0.0;
    for (int c = 0; c < (1 << D); ++c) sum += p[corner_[c]];
    return sum;
  }

 private:
  const float* values_;
  std::array<double, D> min_{}, inv_h_{}, x_max_{};
  std::array<int, D> last_{};
  std::array<std::size_t, D> stride_{};
  std::array<std::size_t, (1 << D)> corner_{};
};

// Folds one result into a per-query sum (as the floor does), so the loop-carried chain is
// one add per query for every variant.
template <int D>
double use(const Sample<D>& r) {
  double l = r.value;
  for (int k = 0; k < D; ++k) l += r.gradient[k];
  return l;
}

// ns per query of one pass of `pass` over n queries.
template <class Pass>
double time_pass(std::size_t n, Pass&& pass) {
  const auto t0 = std::chrono::steady_clock::now();
  const double s = pass();
  const auto t1 = std::chrono::steady_clock::now();
  g_sink = g_sink + s;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n);
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

template <int D>
void run(const Options& opt, int count) {
  Grid<D> grid = make_grid<D>(count);
  const Floor<D> floor(grid);
  Grid<D> hermite = grid;
  if (!hermite.set_interpolation(csef::runtime::Interpolation::CubicHermite)) std::exit(1);
  const std::size_t n = opt.queries;
  using Point = typename Grid<D>::Point;
  for (const char* path : {"coherent", "random"}) {
    const std::vector<double> q =
        std::strcmp(path, "coherent") == 0 ? coherent_path<D>(grid, n) : random_points<D>(grid, n);
    auto floor_pass = [&] {
      double s = 0.0;
      for (std::size_t i = 0; i < n; ++i) s += floor(q.data() + i * D);
      return s;
    };
    auto linear_pass = [&] {
      double s = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const Sample<D> r = grid.sample_multilinear(Eigen::Map<const Point>(q.data() + i * D));
        s += use(r);
      }
      return s;
    };
    auto hermite_pass = [&] {
      double s = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const Sample<D> r = hermite.sample_hermite(Eigen::Map<const Point>(q.data() + i * D));
        s += use(r);
      }
      return s;
    };
    // Warm-up (pages in the data, trains the predictors), then the three variants take
    // turns within every repetition, so a burst of load from elsewhere on the machine hits
    // them alike; the median discards the disturbed repetitions.
    g_sink = g_sink + floor_pass() + linear_pass() + hermite_pass();
    std::vector<double> t_floor, t_linear, t_hermite;
    for (int r = 0; r < opt.reps; ++r) {
      t_floor.push_back(time_pass(n, floor_pass));
      t_linear.push_back(time_pass(n, linear_pass));
      t_hermite.push_back(time_pass(n, hermite_pass));
    }
    const double f = median(t_floor), l = median(t_linear), h = median(t_hermite);
    std::printf("| %d | %d^%d = %zu | %-8s | %6.1f | %6.1f | %6.1f | %5.2f | %5.2f |\n", D, count,
                D, grid.node_count(), path, f, l, h, l / f, h / f);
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
  std::printf("bench_lookup: median of %d passes of %zu queries; ns per value+gradient query\n\n",
              opt.reps, opt.queries);
  std::printf("| D | nodes | path | floor | multilinear | hermite | ml/floor | hermite/floor |\n");
  std::printf("|---|-------|------|------:|------------:|--------:|---------:|--------------:|\n");
  run<2>(opt, 1000);
  run<3>(opt, 100);
  run<4>(opt, 32);
  std::printf("\n(sink %g)\n", static_cast<double>(g_sink));
  return 0;
}
