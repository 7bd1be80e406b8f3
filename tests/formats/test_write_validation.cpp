// write_field refuses an invalid FieldFile with one clear line and writes nothing.
#include <cmath>
#include <functional>
#include <limits>

#include <catch2/catch.hpp>

#include "csef/formats/hdf5_io.hpp"
#include "test_support.hpp"

using namespace csef::formats;
using csef::formats::test::TempDir;

namespace {

struct Case {
  const char* what;
  std::function<void(FieldFile&)> mutate;
  const char* message;
};

const float kNaN = std::numeric_limits<float>::quiet_NaN();

std::vector<Case> cases() {
  return {
      {"empty kind", [](FieldFile& f) { f.kind.clear(); }, "kind is empty"},
      {"no axes", [](FieldFile& f) { f.axes.clear(); },
       "field has 0 axes; csef fields have 1 to 7"},
      {"eight axes",
       [](FieldFile& f) {
         f = test::make_field({2, 2, 2, 2, 2, 2, 2, 2}, false, 0);
       },
       "field has 8 axes; csef fields have 1 to 7"},
      {"axis name with a space", [](FieldFile& f) { f.axes[0].name = "q 0"; },
       "axis 0: name 'q 0' is not a valid name ([A-Za-z_][A-Za-z0-9_]*, at most 64 characters)"},
      {"axis name starting with a digit", [](FieldFile& f) { f.axes[1].name = "1q"; },
       "axis 1: name '1q' is not a valid name"},
      {"empty axis name", [](FieldFile& f) { f.axes[1].name = ""; },
       "axis 1: name '' is not a valid name"},
      {"duplicate axis names", [](FieldFile& f) { f.axes[1].name = "q0"; },
       "name 'q0' is used twice (axes and layers share one namespace)"},
      {"axis named like a layer", [](FieldFile& f) { f.axes[1].name = "value"; },
       "name 'value' is used twice"},
      {"axis named component", [](FieldFile& f) { f.axes[0].name = "component"; },
       "axis name 'component' is reserved for component dimension scales"},
      {"axis with max <= min", [](FieldFile& f) { f.axes[0].axis.max = f.axes[0].axis.min; },
       "axis 'q0': invalid range (min = -0.10000000000000001, max = -0.10000000000000001, "
       "count = 5; need finite min < max and count >= 2)"},
      {"axis with one node", [](FieldFile& f) { f.axes[0].axis.count = 1; },
       "axis 'q0': invalid range"},
      {"axis with NaN min",
       [](FieldFile& f) { f.axes[1].axis.min = std::numeric_limits<double>::quiet_NaN(); },
       "axis 'q1': invalid range (min = nan"},
      {"NUL in units", [](FieldFile& f) { f.axes[0].units = std::string("ra\0d", 4); },
       "axis 'q0': units contains a NUL character"},
      {"value layer misnamed", [](FieldFile& f) { f.value.name = "cost"; },
       "the value layer must be named 'value', not 'cost'"},
      {"value layer with 2 components",
       [](FieldFile& f) {
         f.value.components = 2;
         f.value.data.resize(f.value.data.size() * 2);
       },
       "layer 'value' has 2 components, expected 1"},
      {"value layer too short", [](FieldFile& f) { f.value.data.pop_back(); },
       "layer 'value' has 19 values, expected 20 (20 nodes x 1 component)"},
      {"NaN in value", [](FieldFile& f) { f.value.data[3] = kNaN; },
       "layer 'value' has a non-finite value (nan) at index 3"},
      {"infinity in gradient",
       [](FieldFile& f) { f.gradient->data[5] = std::numeric_limits<float>::infinity(); },
       "layer 'gradient' has a non-finite value (inf) at index 5"},
      {"gradient misnamed", [](FieldFile& f) { f.gradient->name = "grad"; },
       "the gradient layer must be named 'gradient', not 'grad'"},
      {"gradient with the wrong component count",
       [](FieldFile& f) {
         f.gradient->components = 3;
         f.gradient->data.resize(20 * 3);
       },
       "layer 'gradient' has 3 components, expected 2 (one per axis)"},
      {"gradient of the wrong size", [](FieldFile& f) { f.gradient->data.resize(20); },
       "layer 'gradient' has 20 values, expected 40 (20 nodes x 2 components)"},
      {"extra named gradient", [](FieldFile& f) { f.extra_layers[0].name = "gradient"; },
       "extra layer 'gradient': the name is reserved for the value/gradient layers"},
      {"extra with an invalid name", [](FieldFile& f) { f.extra_layers[0].name = "q/star"; },
       "layer name 'q/star' is not a valid name"},
      {"extra named like a component scale",
       [](FieldFile& f) { f.extra_layers[0].name = "component_3"; },
       "layer 'component_3': the name is reserved for component dimension scales"},
      {"duplicate extra layers", [](FieldFile& f) { f.extra_layers.push_back(f.extra_layers[0]); },
       "name 'q_star' is used twice"},
      {"extra with 0 components",
       [](FieldFile& f) {
         f.extra_layers[0].components = 0;
         f.extra_layers[0].data.clear();
       },
       "layer 'q_star' has 0 components; need at least 1"},
      {"extra of the wrong size", [](FieldFile& f) { f.extra_layers[0].data.push_back(1.0f); },
       "layer 'q_star' has 61 values, expected 60 (20 nodes x 3 components)"},
      {"NaN in an extra layer", [](FieldFile& f) { f.extra_layers[0].data[59] = kNaN; },
       "layer 'q_star' has a non-finite value (nan) at index 59"},
      {"attribute with an invalid name",
       [](FieldFile& f) {
         f.attributes.push_back({"bad name", std::int64_t{1}});
       },
       "attribute name 'bad name' is not valid ([A-Za-z_][A-Za-z0-9_.-]*, at most 64 characters)"},
      {"reserved attribute kind",
       [](FieldFile& f) {
         f.attributes.push_back({"kind", std::string("tsef")});
       },
       "attribute 'kind' is reserved by the schema (written by write_field itself)"},
      {"reserved attribute Conventions",
       [](FieldFile& f) {
         f.attributes.push_back({"Conventions", std::string("CF-1.10")});
       },
       "attribute 'Conventions' is reserved by the schema"},
      {"duplicate attribute",
       [](FieldFile& f) {
         f.attributes.push_back({"title", std::string("again")});
       },
       "attribute 'title' is defined twice"},
      {"NaN attribute",
       [](FieldFile& f) {
         f.attributes.push_back({"w", static_cast<double>(kNaN)});
       },
       "attribute 'w' is not finite (nan)"},
      {"NaN in a double array",
       [](FieldFile& f) {
         f.attributes.push_back({"w", std::vector<double>{1.0, static_cast<double>(kNaN)}});
       },
       "attribute 'w' has a non-finite element"},
      {"huge array attribute",
       [](FieldFile& f) {
         f.attributes.push_back({"w", std::vector<double>(5000, 1.0)});
       },
       "attribute 'w' has 5000 elements; at most 4096"},
      {"NUL in a string attribute",
       [](FieldFile& f) {
         f.attributes.push_back({"s", std::string("a\0b", 3)});
       },
       "attribute 's' contains a NUL character"},
  };
}

}  // namespace

TEST_CASE("validate_field accepts the sample fields", "[formats][validation]") {
  CHECK(validate_field(test::small_field()).ok());
  CHECK(validate_field(test::make_field({2, 2, 2, 2, 2, 2, 2})).ok());
  CHECK(validate_field(test::make_field({3}, false, 0)).ok());
}

TEST_CASE("write_field refuses invalid fields and writes nothing", "[formats][validation]") {
  TempDir dir;
  const std::string path = dir.file("bad.h5");
  for (const Case& c : cases()) {
    INFO("case: " << c.what);
    FieldFile f = test::small_field();
    c.mutate(f);
    const auto r = write_field(path, f);
    REQUIRE_FALSE(r.ok());
    INFO("error: " << r.error());
    CHECK(r.error().rfind(path + ": ", 0) == 0);
    CHECK(r.error().find(c.message) != std::string::npos);
    CHECK(r.error().find('\n') == std::string::npos);
    CHECK_FALSE(validate_field(f).ok());
    CHECK(dir.entries().empty());
  }
}

TEST_CASE("write_field refuses a deflate level outside 0..9", "[formats][validation]") {
  TempDir dir;
  const std::string path = dir.file("f.h5");
  for (int level : {-1, 10}) {
    const auto r = write_field(path, test::small_field(), WriteOptions{level});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == path + ": deflate_level " + std::to_string(level) + " is outside 0..9");
  }
  CHECK(dir.entries().empty());
}
