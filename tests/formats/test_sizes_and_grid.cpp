// file_sizes and to_runtime_grid.
#include <filesystem>

#include <catch2/catch.hpp>

#include "csef/formats/hdf5_io.hpp"
#include "test_support.hpp"

using namespace csef::formats;
using csef::formats::test::TempDir;

TEST_CASE("file_sizes reports bytes on disk and raw layer bytes", "[formats][sizes]") {
  TempDir dir;
  const std::string path = dir.file("f.h5");
  const FieldFile f = test::make_field({40, 30, 20});  // value + 3-component gradient + q_star(3)
  REQUIRE(write_field(path, f).ok());
  auto s = file_sizes(path);
  INFO(s.error());
  REQUIRE(s.ok());
  CHECK(s->file_bytes == std::filesystem::file_size(path));
  CHECK(s->raw_bytes == 40u * 30u * 20u * (1 + 3 + 3) * sizeof(float));
}

TEST_CASE("file_sizes names the file and the fault", "[formats][sizes]") {
  TempDir dir;
  const std::string path = dir.file("none.h5");
  auto s = file_sizes(path);
  REQUIRE_FALSE(s.ok());
  CHECK(s.error() == path + ": no such file");
  test::write_text_file(path, "hello");
  s = file_sizes(path);
  REQUIRE_FALSE(s.ok());
  CHECK(s.error() == path + ": not an HDF5 file");
}

TEST_CASE("to_runtime_grid builds the grid from value and gradient", "[formats][runtime]") {
  TempDir dir;
  const std::string path = dir.file("f.h5");
  FieldFile f = test::make_field({6, 5}, true, 0);
  for (float& v : f.value.data) v = 0.5f;  // keep values tame for sampling
  REQUIRE(write_field(path, f).ok());
  auto loaded = read_field(path);
  REQUIRE(loaded.ok());
  auto grid = to_runtime_grid(loaded.value());
  INFO(grid.error());
  REQUIRE(grid.ok());
  CHECK(grid->dim() == 2);
  REQUIRE(grid->axes().size() == 2);
  CHECK(grid->axes()[0].count == 6);
  CHECK(grid->axes()[1].max == f.axes[1].axis.max);
  const double q[2] = {f.axes[0].axis.node(2), f.axes[1].axis.node(3)};
  double value = 0.0;
  (void)grid->sample(q, &value, nullptr);
  CHECK(value == Approx(0.5));

  SECTION("without gradient") {
    loaded->gradient.reset();
    auto g = to_runtime_grid(loaded.value());
    REQUIRE(g.ok());
    CHECK(g->dim() == 2);
  }
  SECTION("a value layer with components is refused") {
    loaded->value.components = 2;
    auto g = to_runtime_grid(loaded.value());
    REQUIRE_FALSE(g.ok());
    CHECK(g.error() == "layer 'value' has 2 components, expected 1");
  }
}
