// The bake is bit-identical for any thread count: every node is computed from its own
// coordinates only.
#include <catch2/catch.hpp>

#include <cstring>

#include "csef/baker/bake_csef.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"

using namespace csef;

TEST_CASE("bake: 1 thread and 2 threads give bit-identical values and gradients") {
  const fields::UpperLimb4 arm;
  auto g = baker::make_grid(arm.info().lower, arm.info().upper, {13, 14, 15, 16});
  REQUIRE(g.ok());
  baker::BakeOptions one, two;
  one.threads = 1;
  one.quiet = two.quiet = true;
  two.threads = 2;
  const auto f = fields::paper_upper_limb4_csef();
  auto a = baker::bake_csef(f, g.value(), one);
  auto b = baker::bake_csef(f, g.value(), two);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b->stats.threads == 2);
  REQUIRE(a->values.size() == b->values.size());
  REQUIRE(a->gradients.size() == 4 * a->values.size());
  CHECK(std::memcmp(a->values.data(), b->values.data(), a->values.size() * sizeof(float)) == 0);
  CHECK(std::memcmp(a->gradients.data(), b->gradients.data(),
                    a->gradients.size() * sizeof(float)) == 0);
  CHECK(a->stats.undefined_gradient_nodes == b->stats.undefined_gradient_nodes);
}

TEST_CASE("bake: values equal fields::evaluate at the nodes") {
  auto f = fields::paper_planar2_csef();
  f.signed_inside = true;
  auto g = baker::make_grid(fields::JointVector::Constant(2, -3), fields::JointVector::Constant(2, 3),
                            {31, 41});
  baker::BakeOptions o;
  o.quiet = true;
  auto b = baker::bake_csef(f, g.value(), o);
  REQUIRE(b.ok());
  fields::JointVector q(2);
  std::uint64_t inside = 0;
  for (std::uint64_t i = 0; i < g->node_count(); ++i) {
    g->node(i, q.data());
    const auto s = fields::evaluate(f, q);
    REQUIRE(b->values[i] == static_cast<float>(s.value));
    REQUIRE(b->gradients[2 * i + 1] == static_cast<float>(s.gradient[1]));
    inside += s.value <= 0;
  }
  CHECK(b->stats.inside_nodes == inside);
  CHECK(inside > 0);
}
