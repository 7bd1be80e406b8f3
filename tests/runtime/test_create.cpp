// Grid<D>::create validation: every fault is refused with its own one-line message.
#include <limits>

#include <catch2/catch.hpp>

#include "csef/runtime/any_grid.hpp"
#include "csef/runtime/grid.hpp"
#include "test_util.hpp"

namespace csef::runtime::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string create_error(std::array<Axis, 2> axes, std::vector<float> values,
                         std::vector<float> gradients = {}) {
  const Result<Grid<2>> g = Grid<2>::create(axes, std::move(values), std::move(gradients));
  REQUIRE_FALSE(g.ok());
  return g.error();
}

TEST_CASE("create accepts a valid grid and precomputes its layout", "[runtime][create]") {
  const std::array<Axis, 2> axes{Axis{0.0, 1.0, 11}, Axis{-1.0, 1.0, 11}};
  std::vector<float> v(121, 1.0f);
  v[17] = 4.0f;
  const Result<Grid<2>> g = Grid<2>::create(axes, v, std::vector<float>(242, 0.5f));
  REQUIRE(g.ok());
  REQUIRE(g.error().empty());
  REQUIRE(g->node_count() == 121);
  REQUIRE(g->max_value() == 4.0);
  REQUIRE(g->has_gradients());
  REQUIRE(g->values() == v);
  REQUIRE_FALSE(g->empty());
  REQUIRE(g->interpolation() == Interpolation::Multilinear);
  // Row-major, axis 1 fastest: node 17 is (1, 6), at q = (0.1, 0.2).
  REQUIRE(g->sample(Vec<2>(0.1, 0.2)).value == Approx(4.0).epsilon(1e-12));
}

TEST_CASE("create rejects each bad input with its message", "[runtime][create]") {
  const Axis good{0.0, 1.0, 11};
  const std::vector<float> v(121, 0.0f);
  CHECK(create_error({good, Axis{0.0, 1.0, 1}}, v) == "axis 1: count 1 < 2");
  CHECK(create_error({Axis{0.0, 1.0, -3}, good}, v) == "axis 0: count -3 < 2");
  CHECK(create_error({Axis{kNaN, 1.0, 11}, good}, v) == "axis 0: min is not finite");
  CHECK(create_error({good, Axis{0.0, kInf, 11}}, v) == "axis 1: max is not finite");
  CHECK(create_error({Axis{1.0, 0.0, 11}, good}, v) == "axis 0: max 0 <= min 1");
  CHECK(create_error({Axis{0.5, 0.5, 11}, good}, v) == "axis 0: max 0.5 <= min 0.5");
  CHECK(create_error({Axis{-1e308, 1e308, 2}, good}, std::vector<float>(22)) ==
        "axis 0: spacing inf is not representable");
  CHECK(create_error({good, good}, std::vector<float>(100)) ==
        "values: 100 entries, axes need 121");
  CHECK(create_error({good, good}, {}) == "values: 0 entries, axes need 121");
  CHECK(create_error({good, good}, v, std::vector<float>(121)) ==
        "gradients: 121 entries, need 0 or 242 (2 per node)");
  {
    std::vector<float> bad = v;
    bad[17] = std::numeric_limits<float>::quiet_NaN();
    CHECK(create_error({good, good}, bad) == "value at node 17 is not finite");
    bad[17] = -std::numeric_limits<float>::infinity();
    CHECK(create_error({good, good}, bad) == "value at node 17 is not finite");
  }
  {
    std::vector<float> bad(242, 0.0f);
    bad[35] = std::numeric_limits<float>::infinity();
    CHECK(create_error({good, good}, v, bad) == "gradient at node 17, axis 1 is not finite");
  }
  // A spacing so fine that |f| / h overflows double: refused, so queries stay finite.
  CHECK(create_error({Axis{0.0, 1e-300, 2}, good}, std::vector<float>(22, 1e30f)) ==
        "axis 0: spacing 1e-300 makes the interpolant overflow for these values");
}

TEST_CASE("AnyGrid::create validates the dimension and forwards Grid errors", "[runtime][create]") {
  for (std::size_t d : {0u, 8u}) {
    const Result<AnyGrid> g = AnyGrid::create(std::vector<Axis>(d), {1.0f});
    REQUIRE_FALSE(g.ok());
    CHECK(g.error() == "axes: " + std::to_string(d) + " given, csef grids have 1 to 7");
  }
  const Result<AnyGrid> g =
      AnyGrid::create({Axis{0.0, 1.0, 11}, Axis{0.0, 1.0, 11}}, std::vector<float>(100));
  REQUIRE_FALSE(g.ok());
  CHECK(g.error() == "values: 100 entries, axes need 121");
}

}  // namespace
}  // namespace csef::runtime::test
