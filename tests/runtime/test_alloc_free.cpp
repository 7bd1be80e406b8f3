// The query path allocates nothing. This executable links csef_alloc_counter, which replaces
// every global operator new and delete with counting versions (so it is separate from
// runtime_tests), and asserts that none runs while grids are queried. Catch2 itself
// allocates, so the counted window holds no assertions: results are checked after it closes.
#include <limits>
#include <new>

#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "csef/runtime/any_grid.hpp"
#include "test_util.hpp"

namespace csef::runtime::test {
namespace {

using Window = csef::test::AllocationCount;

// Runs `body` and returns the operator new/delete calls made meanwhile.
template <class Body>
Window count_during(Body&& body) {
  return csef::test::count_allocations(std::forward<Body>(body));
}

TEST_CASE("the allocation counter sees every kind of new", "[runtime][realtime]") {
  // Guards the guard: if the replacement were not linked in, the real test would pass
  // vacuously.
  const Window w = count_during([] {
    delete new int(1);
    delete[] new double[3];
    delete new (std::nothrow) int(2);
    struct alignas(64) Wide {
      double x[8];
    };
    delete new Wide{};
    delete[] new Wide[2];
    std::vector<int> v(10);
  });
  REQUIRE(w.allocations == 6);
  REQUIRE(w.deallocations == 6);
}

// Queries every sampler of Grid<D> and AnyGrid on `queries` (n x D, row-major).
template <int D>
void query_all(const Grid<D>& grid, const AnyGrid& any, const std::vector<double>& queries,
               std::vector<double>& values, std::vector<double>& gradients,
               std::vector<Status>& status, double& sink) {
  const std::size_t n = queries.size() / D;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Map<const Vec<D>> q(queries.data() + i * D);
    const Sample<D> a = grid.sample(q);
    const Sample<D> b = grid.sample_multilinear(q);
    const Sample<D> c = grid.sample_hermite(q);
    double v = 0.0;
    any.sample(queries.data() + i * D, &v, gradients.data() + i * D);
    any.sample(std::span<const double>(queries.data() + i * D, D), &v,
               std::span<double>(gradients.data() + i * D, D));
    sink += a.value + b.gradient[0] + c.gradient[D - 1] + v;
  }
  grid.sample_batch(queries.data(), n, values.data(), gradients.data(), status.data());
  any.sample_batch(queries.data(), n, values.data(), gradients.data(), status.data());
  any.sample_batch(queries.data(), n, nullptr, nullptr, status.data());
  const Grid<D> empty;
  const AnyGrid empty_any;
  sink += empty.sample(Vec<D>::Zero()).value;
  empty_any.sample(queries.data(), &sink, nullptr);
}

TEMPLATE_TEST_CASE("queries allocate nothing", "[runtime][realtime]", D1, D2, D3, D4, D5, D6, D7) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(900 + D);
  const std::array<Axis, D> axes = random_axes<D>(rng);
  const std::size_t nodes = node_count<D>(axes);
  const std::vector<float> v = random_values(rng, nodes), g = random_values(rng, nodes * D);
  Grid<D> grid = make_grid<D>(axes, v, g);
  Result<AnyGrid> made = AnyGrid::create(std::vector<Axis>(axes.begin(), axes.end()), v, g);
  REQUIRE(made.ok());
  AnyGrid any = std::move(made).value();

  // Inside, outside and non-finite queries: every branch of the query path.
  constexpr std::size_t n = 2000;
  std::vector<double> queries(n * D);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> p = random_point<D>(rng, axes, 0.5);
    for (int k = 0; k < D; ++k) queries[i * D + k] = p[k];
  }
  queries[0] = std::numeric_limits<double>::quiet_NaN();
  queries[D] = std::numeric_limits<double>::infinity();
  std::vector<double> values(n), gradients(n * D);
  std::vector<Status> status(n);
  double sink = 0.0;

  for (Interpolation mode : {Interpolation::Multilinear, Interpolation::CubicHermite}) {
    REQUIRE(grid.set_interpolation(mode).ok());  // not RT: outside the window
    REQUIRE(any.set_interpolation(mode).ok());
    const Window w = count_during([&] {
      for (int rep = 0; rep < 5; ++rep)
        query_all<D>(grid, any, queries, values, gradients, status, sink);
    });
    INFO("mode " << static_cast<int>(mode));
    REQUIRE(w.allocations == 0);
    REQUIRE(w.deallocations == 0);
  }
  REQUIRE(std::isfinite(sink));
}

}  // namespace
}  // namespace csef::runtime::test
