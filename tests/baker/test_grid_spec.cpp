#include <catch2/catch.hpp>

#include <limits>

#include "csef/baker/bake_csef.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/fields/presets.hpp"

using namespace csef;

namespace {
fields::JointVector vec(std::initializer_list<double> v) {
  fields::JointVector out(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}
}  // namespace

TEST_CASE("make_grid: node order is row-major, axis 0 slowest") {
  auto g = baker::make_grid(vec({0, 10}), vec({1, 20}), {3, 5});
  REQUIRE(g.ok());
  CHECK(g->node_count() == 15);
  double q[2];
  g->node(0, q);
  CHECK((q[0] == 0 && q[1] == 10));
  g->node(1, q);
  CHECK((q[0] == 0 && q[1] == 12.5));
  g->node(5, q);
  CHECK((q[0] == 0.5 && q[1] == 10));
  g->node(14, q);
  CHECK((q[0] == 1 && q[1] == 20));
}

TEST_CASE("make_grid: every bad input names its fault") {
  CHECK(baker::make_grid(vec({0}), vec({1}), {1}).error() == "grid axis 1: point count 1 < 2");
  CHECK(baker::make_grid(vec({0, 1}), vec({1, 1}), {3, 3}).error() ==
        "grid axis 2: needs finite lower < upper");
  CHECK(baker::make_grid(vec({0, 0}), vec({1, 1}), {3}).error() ==
        "grid: 1 point counts but 2 joints");
  CHECK(!baker::make_grid(vec({0}), vec({std::numeric_limits<double>::infinity()}), {3}).ok());
  CHECK(baker::make_grid(fields::JointVector(0), fields::JointVector(0), {}).error() ==
        "grid: 0 axes, need 1 to 7");
}

TEST_CASE("bake refuses a grid over the memory bound before allocating") {
  auto g = baker::make_grid(vec({-1, -1, -1, -1, -1, -1, -1}), vec({1, 1, 1, 1, 1, 1, 1}),
                            {200, 200, 200, 200, 200, 200, 200});
  REQUIRE(g.ok());
  fields::CsefDefinition f;
  f.region = fields::Region::point(fields::JointVector::Zero(7));
  f.weights = fields::JointVector::Ones(7);
  baker::BakeOptions o;
  o.max_memory = 1ull << 30;
  auto r = baker::bake_csef(f, g.value(), o);
  REQUIRE(!r.ok());
  CHECK(r.error().find("max_memory allows 1.0 GiB") != std::string::npos);
  CHECK(r.error().find("grid: ") == 0);
}

TEST_CASE("bake rejects a field whose dimension differs from the grid's") {
  auto g = baker::make_grid(vec({0, 0, 0}), vec({1, 1, 1}), {3, 3, 3});
  auto r = baker::bake_csef(fields::paper_planar2_csef(), g.value(), {});
  CHECK(r.error() == "grid: 3 axes but the field has 2 joints");
}
