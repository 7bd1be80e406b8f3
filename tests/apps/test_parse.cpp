#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "csef/config/parse.hpp"

using namespace csef::config;

TEST_CASE("parse_real: decimals and multiples of pi") {
  CHECK(parse_real("0.5").value() == 0.5);
  CHECK(parse_real(" -1e-3 ").value() == -1e-3);
  CHECK(parse_real("pi/4").value() == std::numbers::pi / 4);
  CHECK(parse_real("-pi/3").value() == -std::numbers::pi / 3);
  CHECK(parse_real("17pi/18").value() == Approx(17 * std::numbers::pi / 18));
  CHECK(parse_real("17*pi/18").value() == Approx(17 * std::numbers::pi / 18));
  CHECK(parse_real("pi").value() == std::numbers::pi);
  CHECK(parse_real("abc").error() == "'abc' is not a number");
  CHECK(parse_real("1.5x").error() == "'1.5x' is not a number");
  CHECK(parse_real("pi/0").error() == "'pi/0' is not a number");
  CHECK(parse_real("nan").error() == "'nan' is not a finite number");
  CHECK(parse_real("inf").error() == "'inf' is not a finite number");
  CHECK(!parse_real("").ok());
}

TEST_CASE("lists, integers, booleans and byte counts") {
  CHECK(parse_real_list("1, 2,3").value() == std::vector<double>{1, 2, 3});
  CHECK(parse_real_list("1,,3").error() == "'1,,3' has an empty entry");
  const auto coords = parse_coordinate_list("nan, -inf, pi/2");
  REQUIRE(coords.ok());
  CHECK(std::isnan(coords.value()[0]));
  CHECK(coords.value()[1] == -INFINITY);
  CHECK(parse_coordinate_list("1, x").error() == "'x' is not a number");
  CHECK(parse_integer_list("5, 7", 2, 10).value() == std::vector<int>{5, 7});
  CHECK(parse_integer("1", 2, 10).error() == "'1' is out of range [2, 10]");
  CHECK(parse_integer("2.5", 2, 10).error() == "'2.5' is not a whole number");
  CHECK(parse_bool("Yes").value());
  CHECK(!parse_bool("off").value());
  CHECK(parse_bool("maybe").error() == "'maybe' is not true or false");
  CHECK(parse_bytes("4G").value() == 4ull << 30);
  CHECK(parse_bytes("512MiB").value() == 512ull << 20);
  CHECK(parse_bytes("1000").value() == 1000);
  CHECK(parse_bytes("12X").error() == "'12X' has an unknown unit (use K, M, G or T)");
  CHECK(parse_bytes("-1").error() == "'-1' is not a byte count");
}
