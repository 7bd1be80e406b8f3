// Multilinear interpolation: exactness on multilinear functions, analytic gradient against
// finite differences, node reproduction. D = 1..7, seeded RNG.
#include <catch2/catch.hpp>

#include "csef/runtime/grid.hpp"
#include "test_util.hpp"

namespace csef::runtime::test {
namespace {

TEMPLATE_TEST_CASE("multilinear reproduces multilinear functions exactly", "[runtime][multilinear]",
                   D1, D2, D3, D4, D5, D6, D7) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(1000 + D);
  for (int trial = 0; trial < 5; ++trial) {
    const std::array<Axis, D> axes = random_axes<D>(rng);
    const MultilinearFn<D> f = MultilinearFn<D>::random(rng, axes);
    const Grid<D> grid = make_grid<D>(axes, f.node_values());
    // Exact up to double rounding: a relative 1e-12 of the field's magnitude.
    const double tol = 1e-12 * f.scale();
    for (int i = 0; i < 2000; ++i) {
      const Vec<D> q = random_point<D>(rng, axes);
      const Sample<D> s = grid.sample_multilinear(q);
      REQUIRE(s.status == Status::Ok);
      REQUIRE(std::fabs(s.value - f.value(q)) <= tol);
      const Vec<D> g = f.gradient(q);
      for (int k = 0; k < D; ++k) {
        INFO("axis " << k);
        REQUIRE(std::fabs(s.gradient[k] - g[k]) <= tol / axes[k].spacing());
      }
    }
  }
}

TEMPLATE_TEST_CASE("multilinear gradient matches central differences of its value",
                   "[runtime][multilinear]", D1, D2, D3, D4, D5, D6, D7) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(2000 + D);
  const std::array<Axis, D> axes = random_axes<D>(rng);
  const Grid<D> grid = make_grid<D>(axes, random_values(rng, node_count<D>(axes)));
  for (int i = 0; i < 2000; ++i) {
    // Away from faces the interpolant is affine along each axis, so the central difference
    // is exact but for rounding (values ~1, step 1e-3 h): 1e-9 / h is tight.
    const Vec<D> q = random_cell_interior<D>(rng, axes, 0.1);
    const Sample<D> s = grid.sample_multilinear(q);
    for (int k = 0; k < D; ++k) {
      const double step = 1e-3 * axes[k].spacing();
      Vec<D> qp = q, qm = q;
      qp[k] += step;
      qm[k] -= step;
      const double fd =
          (grid.sample_multilinear(qp).value - grid.sample_multilinear(qm).value) / (2 * step);
      INFO("axis " << k);
      REQUIRE(std::fabs(s.gradient[k] - fd) <= 1e-9 / axes[k].spacing());
    }
  }
}

TEMPLATE_TEST_CASE("node values are reproduced at the nodes", "[runtime][multilinear]", D1, D2, D3,
                   D4, D5, D6, D7) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(3000 + D);
  {
    // Binary-fraction node coordinates: the cell coordinate is exact, so is the value.
    const std::array<Axis, D> axes = dyadic_axes<D>();
    const std::vector<float> values = random_values(rng, node_count<D>(axes));
    const Grid<D> grid = make_grid<D>(axes, values);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Sample<D> s = grid.sample_multilinear(node_point<D>(axes, i));
      REQUIRE(s.status == Status::Ok);
      REQUIRE(s.value == static_cast<double>(values[i]));
    }
  }
  {
    // Arbitrary bounds: node coordinates themselves are rounded, so allow a few ulps.
    const std::array<Axis, D> axes = random_axes<D>(rng);
    const std::vector<float> values = random_values(rng, node_count<D>(axes));
    const Grid<D> grid = make_grid<D>(axes, values);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Sample<D> s = grid.sample_multilinear(node_point<D>(axes, i));
      REQUIRE(s.status == Status::Ok);
      REQUIRE(std::fabs(s.value - values[i]) <= 1e-12);
    }
  }
}

TEST_CASE("cell index convention: interior nodes start the upper cell", "[runtime][multilinear]") {
  // f = 0 on nodes 0, 1 and 3 on node 2 (x = 0, 1, 2): the gradient at x = 1 is the upper
  // cell's slope (3), at x = 2 (the last node) the last cell's slope (3), at x = 0 zero.
  const Grid<1> grid = make_grid<1>({Axis{0.0, 2.0, 3}}, {0.0f, 0.0f, 3.0f});
  REQUIRE(grid.sample_multilinear(Vec<1>(0.0)).gradient[0] == 0.0);
  REQUIRE(grid.sample_multilinear(Vec<1>(1.0)).gradient[0] == 3.0);
  REQUIRE(grid.sample_multilinear(Vec<1>(2.0)).gradient[0] == 3.0);
  REQUIRE(grid.sample_multilinear(Vec<1>(2.0)).value == 3.0);
  REQUIRE(grid.sample_multilinear(Vec<1>(1.5)).value == 1.5);
}

TEST_CASE("sample() follows the interpolation mode", "[runtime][multilinear]") {
  std::mt19937_64 rng(77);
  const std::array<Axis, 2> axes = random_axes<2>(rng);
  auto [v, g] = smooth_field<2>(axes);
  Grid<2> grid = make_grid<2>(axes, v, g);
  const Vec<2> q = random_cell_interior<2>(rng, axes);
  REQUIRE(grid.interpolation() == Interpolation::Multilinear);
  REQUIRE(grid.sample(q).value == grid.sample_multilinear(q).value);
  REQUIRE(grid.set_interpolation(Interpolation::CubicHermite).ok());
  REQUIRE(grid.interpolation() == Interpolation::CubicHermite);
  REQUIRE(grid.sample(q).value == grid.sample_hermite(q).value);
  REQUIRE(grid.sample(q).value != grid.sample_multilinear(q).value);
  REQUIRE(grid.set_interpolation(Interpolation::Multilinear).ok());
  REQUIRE(grid.sample(q).value == grid.sample_multilinear(q).value);
}

}  // namespace
}  // namespace csef::runtime::test
