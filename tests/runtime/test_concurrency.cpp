// Concurrent queries on one const grid give exactly the serial results.
#include <thread>

#include <catch2/catch.hpp>

#include "csef/runtime/any_grid.hpp"
#include "test_util.hpp"

namespace csef::runtime::test {
namespace {

TEST_CASE("threads querying one grid get the serial results", "[runtime][concurrency]") {
  std::mt19937_64 rng(800);
  const std::array<Axis, 3> axes = random_axes<3>(rng, 30);
  auto [v, g] = smooth_field<3>(axes);
  Grid<3> grid = make_grid<3>(axes, v, g);
  REQUIRE(grid.set_interpolation(Interpolation::CubicHermite).ok());
  Result<AnyGrid> any = AnyGrid::create(std::vector<Axis>(axes.begin(), axes.end()), v, g);
  REQUIRE(any.ok());

  constexpr std::size_t n = 20000;
  std::vector<double> q(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<3> p = random_point<3>(rng, axes, 0.2);
    for (int k = 0; k < 3; ++k) q[3 * i + k] = p[k];
  }
  // Serial reference: value and gradient of each query, both grids.
  auto run = [&](std::vector<double>& out) {
    out.assign(8 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const Sample<3> s = grid.sample(Eigen::Map<const Vec<3>>(q.data() + 3 * i));
      out[8 * i] = s.value;
      for (int k = 0; k < 3; ++k) out[8 * i + 1 + k] = s.gradient[k];
      any->sample(q.data() + 3 * i, &out[8 * i + 4], &out[8 * i + 5]);
    }
  };
  std::vector<double> serial;
  run(serial);

  constexpr int kThreads = 4;
  std::vector<std::vector<double>> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) threads.emplace_back([&, t] { run(results[t]); });
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t) {
    INFO("thread " << t);
    REQUIRE(results[t].size() == serial.size());
    REQUIRE(std::memcmp(results[t].data(), serial.data(), serial.size() * sizeof(double)) == 0);
  }
}

}  // namespace
}  // namespace csef::runtime::test
