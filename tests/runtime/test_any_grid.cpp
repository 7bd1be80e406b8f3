// AnyGrid: bit-for-bit agreement with Grid<D>, dimension checks, empty grids, copy on write.
#include <limits>

#include <catch2/catch.hpp>

#include "csef/runtime/any_grid.hpp"
#include "test_util.hpp"

namespace csef::runtime::test {
namespace {

TEMPLATE_TEST_CASE("AnyGrid agrees bit for bit with Grid<D>", "[runtime][any_grid]", D1, D2, D3, D4,
                   D5, D6, D7) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(500 + D);
  const std::array<Axis, D> axes = random_axes<D>(rng);
  const std::size_t nodes = node_count<D>(axes);
  const std::vector<float> v = random_values(rng, nodes), g = random_values(rng, nodes * D);
  Grid<D> grid = make_grid<D>(axes, v, g);
  Result<AnyGrid> made = AnyGrid::create(std::vector<Axis>(axes.begin(), axes.end()), v, g);
  REQUIRE(made.ok());
  AnyGrid any = std::move(made).value();
  REQUIRE(any.dim() == D);
  REQUIRE_FALSE(any.empty());
  REQUIRE(any.as<D>() != nullptr);
  REQUIRE(any.as<D>()->values() == v);
  REQUIRE(any.axes().size() == static_cast<std::size_t>(D));
  if constexpr (D > 1) REQUIRE(any.as<D - 1>() == nullptr);
  if constexpr (D < kMaxDim) REQUIRE(any.as<D + 1>() == nullptr);

  constexpr std::size_t n = 300;
  std::vector<double> q(n * D);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> p = random_point<D>(rng, axes, 0.5);  // about a third out of bounds
    for (int k = 0; k < D; ++k) q[i * D + k] = p[k];
  }
  q[D] = std::numeric_limits<double>::quiet_NaN();
  for (Interpolation mode : {Interpolation::Multilinear, Interpolation::CubicHermite}) {
    REQUIRE(grid.set_interpolation(mode).ok());
    REQUIRE(any.set_interpolation(mode).ok());
    REQUIRE(any.interpolation() == mode);
    REQUIRE(any.as<D>()->interpolation() == mode);
    std::vector<double> bv(n), bg(n * D);
    std::vector<Status> bs(n);
    any.sample_batch(q.data(), n, bv.data(), bg.data(), bs.data());
    for (std::size_t i = 0; i < n; ++i) {
      const Sample<D> s = grid.sample(Eigen::Map<const Vec<D>>(q.data() + i * D));
      double value = 0.0;
      std::array<double, D> gradient;
      const Status st = any.sample(q.data() + i * D, &value, gradient.data());
      REQUIRE(st == s.status);
      REQUIRE(same_bits(value, s.value));
      REQUIRE(same_bits(bv[i], s.value));
      REQUIRE(bs[i] == s.status);
      for (int k = 0; k < D; ++k) {
        REQUIRE(same_bits(gradient[k], s.gradient[k]));
        REQUIRE(same_bits(bg[i * D + k], s.gradient[k]));
      }
      // The span overload and a null gradient give the same value.
      double value2 = 0.0, value3 = 0.0;
      REQUIRE(any.sample(std::span<const double>(q.data() + i * D, D), &value2) == s.status);
      REQUIRE(any.sample(q.data() + i * D, &value3, nullptr) == s.status);
      REQUIRE(same_bits(value2, s.value));
      REQUIRE(same_bits(value3, s.value));
    }
  }
}

TEST_CASE("AnyGrid reports DimensionMismatch for wrongly sized queries", "[runtime][any_grid]") {
  std::mt19937_64 rng(600);
  const std::array<Axis, 3> axes = random_axes<3>(rng);
  Result<AnyGrid> any = AnyGrid::create(std::vector<Axis>(axes.begin(), axes.end()),
                                        random_values(rng, node_count<3>(axes)));
  REQUIRE(any.ok());
  const std::vector<double> q4{0.1, 0.2, 0.3, 0.4};
  std::vector<double> g(3, 9.0), g4(4, 9.0);
  double value = 9.0;
  REQUIRE(any->sample(q4, &value, g) == Status::DimensionMismatch);
  REQUIRE(value == 0.0);
  REQUIRE(g == std::vector<double>(3, 0.0));
  value = 9.0;
  REQUIRE(any->sample(std::span<const double>(q4.data(), 2), &value) == Status::DimensionMismatch);
  REQUIRE(value == 0.0);
  // Right q, wrong gradient size.
  REQUIRE(any->sample(std::span<const double>(q4.data(), 3), &value, g4) ==
          Status::DimensionMismatch);
  REQUIRE(g4 == std::vector<double>(4, 0.0));
  REQUIRE(any->sample(std::span<const double>(q4.data(), 3), &value, g) !=
          Status::DimensionMismatch);
}

TEST_CASE("an empty AnyGrid answers NotLoaded", "[runtime][any_grid]") {
  AnyGrid any;
  REQUIRE(any.empty());
  REQUIRE(any.dim() == 0);
  REQUIRE(any.as<1>() == nullptr);
  REQUIRE(any.as<7>() == nullptr);
  const double q[3] = {0.0, 0.0, 0.0};
  double value = 5.0, gradient[3] = {1, 1, 1};
  REQUIRE(any.sample(q, &value, gradient) == Status::NotLoaded);
  REQUIRE(value == 0.0);
  value = 5.0;
  REQUIRE(any.sample(std::span<const double>(q, 3), &value, gradient) == Status::NotLoaded);
  REQUIRE(value == 0.0);
  REQUIRE((gradient[0] == 0.0 && gradient[1] == 0.0 && gradient[2] == 0.0));
  double values[2] = {5.0, 5.0};
  Status status[2] = {Status::Ok, Status::Ok};
  any.sample_batch(q, 2, values, nullptr, status);
  REQUIRE((values[0] == 0.0 && values[1] == 0.0));
  REQUIRE((status[0] == Status::NotLoaded && status[1] == Status::NotLoaded));
  REQUIRE_FALSE(any.set_interpolation(Interpolation::Multilinear).ok());
}

TEST_CASE("AnyGrid copies share data but not the interpolation mode", "[runtime][any_grid]") {
  std::mt19937_64 rng(700);
  const std::array<Axis, 2> axes = random_axes<2>(rng);
  const std::size_t n = node_count<2>(axes);
  Result<AnyGrid> made = AnyGrid::create(std::vector<Axis>(axes.begin(), axes.end()),
                                         random_values(rng, n), random_values(rng, 2 * n));
  REQUIRE(made.ok());
  const AnyGrid a = made.value();
  AnyGrid b = a;
  REQUIRE(a.as<2>() == b.as<2>());  // a copy is cheap: same grid
  REQUIRE(b.set_interpolation(Interpolation::CubicHermite).ok());
  REQUIRE(a.interpolation() == Interpolation::Multilinear);
  REQUIRE(a.as<2>()->interpolation() == Interpolation::Multilinear);
  REQUIRE(b.as<2>()->interpolation() == Interpolation::CubicHermite);
  REQUIRE(a.as<2>() != b.as<2>());
  REQUIRE(a.as<2>()->values() == b.as<2>()->values());
  const double q[2] = {axes[0].min + 0.3 * axes[0].spacing(),
                       axes[1].min + 0.6 * axes[1].spacing()};
  double va = 0, vb = 0;
  REQUIRE(a.sample(q, &va, nullptr) == Status::Ok);
  REQUIRE(b.sample(q, &vb, nullptr) == Status::Ok);
  REQUIRE(va == a.as<2>()->sample_multilinear(Vec<2>(q[0], q[1])).value);
  REQUIRE(vb == a.as<2>()->sample_hermite(Vec<2>(q[0], q[1])).value);
  // Sole owner: changes in place (no copy).
  const Grid<2>* before = b.as<2>();
  REQUIRE(b.set_interpolation(Interpolation::Multilinear).ok());
  REQUIRE(b.as<2>() == before);
  // Without gradients Hermite is refused with Grid's message.
  Result<AnyGrid> plain =
      AnyGrid::create(std::vector<Axis>(axes.begin(), axes.end()), random_values(rng, n));
  REQUIRE(plain.ok());
  const Result<void> r = plain->set_interpolation(Interpolation::CubicHermite);
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.error() == "interpolation: cubic Hermite needs node gradients; this grid has none");
  REQUIRE(plain->interpolation() == Interpolation::Multilinear);
}

}  // namespace
}  // namespace csef::runtime::test
