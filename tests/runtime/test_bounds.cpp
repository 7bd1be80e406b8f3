// The out-of-bounds rule, non-finite inputs, empty grids, and sample_batch.
#include <limits>

#include <catch2/catch.hpp>

#include "csef/runtime/grid.hpp"
#include "test_util.hpp"

namespace csef::runtime::test {
namespace {

// Every combination of below / inside / above per axis except all-inside: each face, edge
// and corner region of the box. Calls check(q) for a few points in each region.
template <int D, class Check>
void for_each_outside_region(std::mt19937_64& rng, const std::array<Axis, D>& axes, Check check) {
  int regions = 1;
  for (int k = 0; k < D; ++k) regions *= 3;
  for (int r = 0; r < regions; ++r) {
    int code = r;
    std::array<int, D> side;
    bool outside = false;
    for (int k = 0; k < D; ++k) {
      side[k] = code % 3 - 1;
      code /= 3;
      outside |= side[k] != 0;
    }
    if (!outside) continue;
    for (int i = 0; i < 20; ++i) {
      Vec<D> q = random_point<D>(rng, axes);
      for (int k = 0; k < D; ++k) {
        const double d = uniform(rng, 1e-6, 2.0);
        if (side[k] < 0) q[k] = axes[k].min - d;
        if (side[k] > 0) q[k] = axes[k].max + d;
      }
      check(q);
    }
  }
}

template <int D>
Vec<D> clamp_to_box(const std::array<Axis, D>& axes, Vec<D> q) {
  for (int k = 0; k < D; ++k) q[k] = std::clamp(q[k], axes[k].min, axes[k].max);
  return q;
}

TEMPLATE_TEST_CASE("out of bounds extends a multilinear field linearly from the box",
                   "[runtime][bounds]", D1, D2, D3) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(100 + D);
  const std::array<Axis, D> axes = random_axes<D>(rng);
  const MultilinearFn<D> f = MultilinearFn<D>::random(rng, axes);
  const Grid<D> grid = make_grid<D>(axes, f.node_values());
  const double tol = 1e-12 * f.scale();
  // Independent reference: the closed-form f and its gradient at the clamped point.
  for_each_outside_region<D>(rng, axes, [&](const Vec<D>& q) {
    const Vec<D> qc = clamp_to_box<D>(axes, q);
    const Vec<D> g = f.gradient(qc);
    const double expected = f.value(qc) + g.dot(q - qc);
    const Sample<D> s = grid.sample_multilinear(q);
    REQUIRE(s.status == Status::OutOfBounds);
    REQUIRE(std::fabs(s.value - expected) <= tol * (1.0 + (q - qc).norm()) * 10);
    for (int k = 0; k < D; ++k) REQUIRE(std::fabs(s.gradient[k] - g[k]) <= tol / axes[k].spacing());
  });
}

TEMPLATE_TEST_CASE("out of bounds rule holds for both modes on every side and corner",
                   "[runtime][bounds]", D2, D3) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(200 + D);
  const std::array<Axis, D> axes = random_axes<D>(rng);
  const std::size_t n = node_count<D>(axes);
  Grid<D> grid = make_grid<D>(axes, random_values(rng, n), random_values(rng, n * D, -2.0, 2.0));
  for (Interpolation mode : {Interpolation::Multilinear, Interpolation::CubicHermite}) {
    REQUIRE(grid.set_interpolation(mode).ok());
    for_each_outside_region<D>(rng, axes, [&](const Vec<D>& q) {
      const Vec<D> qc = clamp_to_box<D>(axes, q);
      const Sample<D> in = grid.sample(qc);
      REQUIRE(in.status == Status::Ok);
      const Sample<D> s = grid.sample(q);
      REQUIRE(s.status == Status::OutOfBounds);
      REQUIRE(s.gradient == in.gradient);  // same clamped point, same cell: identical
      REQUIRE(s.value == Approx(in.value + in.gradient.dot(q - qc)).epsilon(0.0).margin(1e-12));
    });
  }
}

TEST_CASE("points on the box surface are inside", "[runtime][bounds]") {
  const Grid<2> grid =
      make_grid<2>({Axis{0.0, 1.0, 3}, Axis{-1.0, 1.0, 5}}, std::vector<float>(15, 2.0f));
  for (const Vec<2>& q :
       {Vec<2>(0.0, -1.0), Vec<2>(1.0, 1.0), Vec<2>(0.0, 0.3), Vec<2>(0.5, 1.0)}) {
    const Sample<2> s = grid.sample(q);
    REQUIRE(s.status == Status::Ok);
    REQUIRE(s.value == 2.0);
  }
  REQUIRE(grid.sample(Vec<2>(std::nextafter(1.0, 2.0), 0.0)).status == Status::OutOfBounds);
}

TEST_CASE("non-finite coordinates give InvalidInput with finite outputs", "[runtime][bounds]") {
  std::mt19937_64 rng(300);
  const std::array<Axis, 3> axes = random_axes<3>(rng);
  const std::size_t n = node_count<3>(axes);
  std::vector<float> v = random_values(rng, n);
  v[n / 2] = 7.5f;  // the maximum
  Grid<3> grid = make_grid<3>(axes, v, random_values(rng, 3 * n));
  REQUIRE(grid.max_value() == 7.5);
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (Interpolation mode : {Interpolation::Multilinear, Interpolation::CubicHermite}) {
    REQUIRE(grid.set_interpolation(mode).ok());
    for (double b : bad) {
      for (int k = 0; k < 3; ++k) {
        Vec<3> q = random_point<3>(rng, axes, 1.0);
        q[k] = b;
        for (const Sample<3>& s :
             {grid.sample(q), grid.sample_multilinear(q), grid.sample_hermite(q)}) {
          REQUIRE(s.status == Status::InvalidInput);
          REQUIRE(s.value == 7.5);
          REQUIRE(s.gradient == Vec<3>::Zero());
        }
        double value = 0, gradient[3] = {1, 1, 1};
        Status status = Status::Ok;
        grid.sample_batch(q.data(), 1, &value, gradient, &status);
        REQUIRE(status == Status::InvalidInput);
        REQUIRE(value == 7.5);
        REQUIRE((gradient[0] == 0 && gradient[1] == 0 && gradient[2] == 0));
      }
    }
  }
}

TEST_CASE("far out-of-bounds queries stay finite", "[runtime][bounds]") {
  const Grid<2> grid = make_grid<2>({Axis{0.0, 1.0, 2}, Axis{0.0, 1.0, 2}},
                                    {0.0f, 1e30f, -1e30f, 3e38f}, std::vector<float>(8, 3e38f));
  const double big = std::numeric_limits<double>::max();
  for (Interpolation mode : {Interpolation::Multilinear, Interpolation::CubicHermite}) {
    for (const Vec<2>& q : {Vec<2>(big, 0.5), Vec<2>(-big, -big), Vec<2>(big, -big),
                            Vec<2>(1e300, 1e300), Vec<2>(-1e308, 0.5)}) {
      Grid<2> g = grid;
      REQUIRE(g.set_interpolation(mode).ok());
      const Sample<2> s = g.sample(q);
      REQUIRE(s.status == Status::OutOfBounds);
      REQUIRE(std::isfinite(s.value));
      REQUIRE(s.gradient.allFinite());
    }
  }
}

TEMPLATE_TEST_CASE("an empty grid answers NotLoaded with zeros", "[runtime][bounds]", D1, D4, D7) {
  constexpr int D = TestType::value;
  const Grid<D> grid;
  REQUIRE(grid.empty());
  const Vec<D> q = Vec<D>::Constant(0.5);
  for (const Sample<D>& s : {grid.sample(q), grid.sample_multilinear(q), grid.sample_hermite(q)}) {
    REQUIRE(s.status == Status::NotLoaded);
    REQUIRE(s.value == 0.0);
    REQUIRE(s.gradient == Vec<D>::Zero());
  }
  double value = 1.0;
  Status status = Status::Ok;
  grid.sample_batch(q.data(), 1, &value, nullptr, &status);
  REQUIRE(status == Status::NotLoaded);
  REQUIRE(value == 0.0);
}

TEST_CASE("a moved-from grid answers NotLoaded", "[runtime][bounds]") {
  std::mt19937_64 rng(450);
  const std::array<Axis, 3> axes = random_axes<3>(rng);
  Grid<3> a = make_grid<3>(axes, random_values(rng, node_count<3>(axes)));
  const Vec<3> q = random_cell_interior<3>(rng, axes);
  const double expected = a.sample(q).value;
  Grid<3> b = std::move(a);
  REQUIRE(b.sample(q).value == expected);
  REQUIRE(a.sample(q).status == Status::NotLoaded);  // NOLINT(bugprone-use-after-move)
  REQUIRE(a.sample(q).value == 0.0);
  Grid<3> c;
  c = std::move(b);
  REQUIRE(c.sample(q).value == expected);
  REQUIRE(b.sample(q).status == Status::NotLoaded);  // NOLINT(bugprone-use-after-move)
  const Grid<3> d = c;                               // copies keep their box
  REQUIRE(d.sample(q).value == expected);
  REQUIRE(c.sample(q).value == expected);
}

TEST_CASE("sample_batch matches sample and skips null outputs", "[runtime][bounds]") {
  std::mt19937_64 rng(400);
  const std::array<Axis, 3> axes = random_axes<3>(rng);
  const std::size_t nodes = node_count<3>(axes);
  Grid<3> grid = make_grid<3>(axes, random_values(rng, nodes), random_values(rng, 3 * nodes));
  REQUIRE(grid.set_interpolation(Interpolation::CubicHermite).ok());
  constexpr std::size_t n = 500;
  std::vector<double> q(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<3> p = random_point<3>(rng, axes, 0.3);
    for (int k = 0; k < 3; ++k) q[3 * i + k] = p[k];
  }
  q[3 * 7 + 1] = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values(n), gradients(3 * n);
  std::vector<Status> status(n);
  grid.sample_batch(q.data(), n, values.data(), gradients.data(), status.data());
  for (std::size_t i = 0; i < n; ++i) {
    const Sample<3> s = grid.sample(Eigen::Map<const Vec<3>>(q.data() + 3 * i));
    REQUIRE(same_bits(values[i], s.value));
    for (int k = 0; k < 3; ++k) REQUIRE(same_bits(gradients[3 * i + k], s.gradient[k]));
    REQUIRE(status[i] == s.status);
  }
  REQUIRE(status[7] == Status::InvalidInput);
  // Each output alone; the others null.
  std::vector<double> v2(n, -1.0), g2(3 * n, -1.0);
  std::vector<Status> s2(n, Status::NotLoaded);
  grid.sample_batch(q.data(), n, v2.data(), nullptr, nullptr);
  grid.sample_batch(q.data(), n, nullptr, g2.data(), nullptr);
  grid.sample_batch(q.data(), n, nullptr, nullptr, s2.data());
  grid.sample_batch(q.data(), n, nullptr, nullptr, nullptr);
  REQUIRE(v2 == values);
  REQUIRE(g2 == gradients);
  REQUIRE(s2 == status);
  grid.sample_batch(q.data(), 0, nullptr, nullptr, nullptr);  // n = 0: nothing to do
}

}  // namespace
}  // namespace csef::runtime::test
