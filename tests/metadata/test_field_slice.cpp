// metadata::write_slice_csv against a closed form: n-linear interpolation reproduces a field
// that is linear in every axis exactly, so every pixel's value and gradient are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/field_slice.hpp"

namespace {

using csef::formats::FieldFile;

// f(q) = 1 + 0.5 q1 - 0.25 q2 + 2 q3 on [0,1] x [-1,1] x [0,2] (rad), 5 x 9 x 3 nodes.
double linear(double q1, double q2, double q3) { return 1.0 + 0.5 * q1 - 0.25 * q2 + 2.0 * q3; }

FieldFile linear_field() {
  FieldFile f;
  f.kind = "csef";
  f.axes = {{"q1", "rad", "a", {0.0, 1.0, 5}},
            {"q2", "rad", "b", {-1.0, 1.0, 9}},
            {"q3", "rad", "c", {0.0, 2.0, 3}}};
  f.value.name = "value";
  f.value.units = "rad";
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 3; ++k)
        f.value.data.push_back(static_cast<float>(linear(i / 4.0, -1.0 + j / 4.0, k * 1.0)));
  return f;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
  return out;
}

}  // namespace

TEST_CASE("slice: values and gradients of a linear field, and the fixed coordinate in every row") {
  const FieldFile f = linear_field();
  auto grid = csef::formats::to_runtime_grid(f);
  REQUIRE(grid.ok());
  const csef::metadata::SliceRequest r{2, 0, 6, {0.0, 0.3, 0.0}};  // q3 x q1 at q2 = 0.3
  REQUIRE(csef::metadata::check_slice(f, r).ok());
  CHECK(csef::metadata::fixed_coordinates(f, r) == "q2 = 0.3 rad");
  std::ostringstream csv;
  csv.precision(17);
  const csef::metadata::SliceRange range = csef::metadata::write_slice_csv(f, *grid, r, csv);
  CHECK(std::isinf(range.cut));  // no reachable layer
  std::stringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  CHECK(line == "q3,q1,value,g_q3,g_q1,status,q2");
  int rows = 0;
  double lo = INFINITY, hi = -INFINITY;
  while (std::getline(lines, line)) {
    const std::vector<std::string> c = split(line);
    REQUIRE(c.size() == 7);
    const double q3 = std::stod(c[0]), q1 = std::stod(c[1]), v = std::stod(c[2]);
    // Pixel centres: q3 = 2 (col + 0.5) / 6, q1 = 1 - (row + 0.5) / 6 (rows top-down).
    CHECK(q3 == Approx(2.0 * (rows % 6 + 0.5) / 6).margin(1e-15));
    CHECK(q1 == Approx(1.0 - (rows / 6 + 0.5) / 6).margin(1e-15));
    CHECK(v == Approx(linear(q1, 0.3, q3)).margin(1e-6));  // float32 nodes
    CHECK(std::stod(c[3]) == Approx(2.0).margin(1e-6));
    CHECK(std::stod(c[4]) == Approx(0.5).margin(1e-6));
    CHECK(c[5] == "ok");
    CHECK(std::stod(c[6]) == 0.3);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    ++rows;
  }
  CHECK(rows == 36);
  CHECK(range.lo == lo);
  CHECK(range.hi == hi);
}

TEST_CASE("slice: bad requests are refused by name") {
  const FieldFile f = linear_field();
  using csef::metadata::check_slice;
  CHECK(check_slice(f, {0, 0, 4, {0, 0, 0}}).error() == "need two different axes in 1..3");
  CHECK(check_slice(f, {0, 3, 4, {0, 0, 0}}).error() == "need two different axes in 1..3");
  CHECK(check_slice(f, {0, 1, 4, {0, 0}}).error() == "the slice point needs 3 numbers");
  CHECK(check_slice(f, {0, 1, 4, {0, NAN, 0}}).error() ==
        "the slice point has a non-finite coordinate");
  CHECK(csef::metadata::default_slice_point(f) == std::vector<double>{0.5, 0.0, 1.0});
}
