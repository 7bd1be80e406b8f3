// Regions as one type: names, validation and the values a file records, round trip; a level
// set has no closed form and evaluate() says so.
#include <catch2/catch.hpp>

#include "csef/fields/csef.hpp"
#include "csef/fields/region.hpp"

using namespace csef::fields;

TEST_CASE("region: names round trip and unknown names are refused") {
  for (RegionKind k : {RegionKind::Point, RegionKind::Ball, RegionKind::Box, RegionKind::LevelSet})
    CHECK(region_kind_from_string(to_string(k)) == k);
  CHECK(to_string(RegionKind::LevelSet) == "assessor");
  CHECK_FALSE(region_kind_from_string("sphere").has_value());
  CHECK(is_analytic(RegionKind::Box));
  CHECK_FALSE(is_analytic(RegionKind::LevelSet));
}

TEST_CASE("region: recorded parameters rebuild the same region, in the file's order") {
  JointVector c(3), lo(3), hi(3);
  c << 0.1, -0.2, 0.3;
  lo << -1, -2, -3;
  hi << 1, 2, 3;
  Region level = Region::point(c);
  level.kind = RegionKind::LevelSet;
  for (const Region& r : {Region::point(c), Region::ball(c, 0.25), Region::box(lo, hi), level}) {
    const ModelParameters p = region_parameters(r);
    REQUIRE(!p.empty());
    CHECK(p.front().name == (r.kind == RegionKind::Box ? "box_lower" : "q_opt"));
    csef::Result<Region> back = region_from_parameters(p, r.kind, 3);
    REQUIRE(back.ok());
    CHECK(back->kind == r.kind);
    CHECK(back->dim() == 3);
    if (r.kind == RegionKind::Box) {
      CHECK(back->lower == lo);
      CHECK(back->upper == hi);
    } else {
      CHECK(back->center == c);
    }
    CHECK(back->epsilon == r.epsilon);
    CHECK(validate(back.value(), 3).ok());
    CHECK(region_from_parameters(p, r.kind, 2).error().find("entries, the field has 2 joints") !=
          std::string::npos);
  }
  CHECK(region_from_parameters({}, RegionKind::Ball, 3).error() == "attribute 'q_opt' is missing");
}

TEST_CASE("region: validation names the fault in one line") {
  JointVector c(2), lo(2), hi(2);
  c << 0.0, 0.0;
  lo << 0.0, 1.0;
  hi << 1.0, 0.5;
  CHECK(validate(Region::box(lo, hi), 2).error() ==
        "region box: axis 2 needs finite lower <= upper");
  CHECK(validate(Region::ball(c, -1.0), 2).error() == "epsilon: must be finite and >= 0");
  CHECK(validate(Region::point(c), 3).error() == "q_opt: 2 entries, weights have 3");
  CHECK(validate(Region::point(c), 2).ok());
}

TEST_CASE("region: a level set has no closed form") {
  CsefDefinition f;
  f.region = Region::point(JointVector::Zero(2));
  f.region.kind = RegionKind::LevelSet;
  f.weights = JointVector::Ones(2);
  const FieldSample s = evaluate(f, JointVector::Ones(2));
  CHECK(s.status == FieldStatus::InvalidInput);
  CHECK(s.value == 0.0);
  CHECK(s.gradient == JointVector::Zero(2));
  CHECK(validate(f).error().find("region assessor: no closed-form distance") == 0);
}
