// The lossy mode of write_field (WriteOptions::quantize_error): a quantised file's values are
// within the stated error of the lossless file's, the bound is recorded, reading is
// unchanged, and the file is smaller.
#include <cmath>
#include <filesystem>
#include <variant>

#include <catch2/catch.hpp>

#include "csef/formats/hdf5_io.hpp"
#include "test_support.hpp"

using namespace csef::formats;
using csef::formats::test::TempDir;

namespace {

const Attribute* quantize_test_attribute(const FieldFile& f, const std::string& name) {
  for (const Attribute& a : f.attributes) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("a quantised file is within the stated error of the lossless one",
          "[formats][quantize]") {
  const double e = GENERATE(1e-2, 1e-4, 3e-6);
  CAPTURE(e);
  TempDir dir;
  const FieldFile f = test::make_field({40, 50, 60}, true, 3);
  const std::string exact = dir.file("exact.h5"), lossy = dir.file("lossy.h5");
  REQUIRE(write_field(exact, f).ok());
  WriteOptions options;
  options.quantize_error = e;
  REQUIRE(write_field(lossy, f, options).ok());
  const auto a = read_field(exact), b = read_field(lossy);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  const FieldFile& x = a.value();
  const FieldFile& y = b.value();

  double worst_value = 0.0;
  for (std::size_t i = 0; i < x.value.data.size(); ++i) {
    worst_value = std::max(worst_value, std::fabs(static_cast<double>(y.value.data[i]) -
                                                  static_cast<double>(x.value.data[i])));
  }
  CHECK(worst_value <= e);
  CHECK(worst_value > 0.1 * e);  // the mode does quantise (a step is between e and 2 e)
  const std::size_t d = x.axes.size();
  for (std::size_t i = 0; i < x.gradient->data.size(); ++i) {
    const double h = x.axes[i % d].axis.spacing();
    REQUIRE(std::fabs(static_cast<double>(y.gradient->data[i]) -
                      static_cast<double>(x.gradient->data[i])) <= e / h);
  }
  // Extra layers are stored exactly.
  REQUIRE(y.extra_layers.size() == 1);
  CHECK(y.extra_layers[0].data == x.extra_layers[0].data);
  // The bound is recorded (float64 root attribute), and only in the lossy file.
  CHECK(quantize_test_attribute(x, "quantize_error") == nullptr);
  const Attribute* bound = quantize_test_attribute(y, "quantize_error");
  REQUIRE(bound != nullptr);
  REQUIRE(std::holds_alternative<double>(bound->value));
  CHECK(std::get<double>(bound->value) == e);
  CHECK(std::filesystem::file_size(lossy) < std::filesystem::file_size(exact));

  // The runtime grid interpolates within e (1 + D / 4) of the lossless one (Hermite: the
  // phi weights sum to 1, the psi weights of each axis to at most 1/4 in magnitude).
  auto ga = to_runtime_grid(x), gb = to_runtime_grid(y);
  REQUIRE(ga.ok());
  REQUIRE(gb.ok());
  REQUIRE(ga->set_interpolation(csef::runtime::Interpolation::CubicHermite).ok());
  REQUIRE(gb->set_interpolation(csef::runtime::Interpolation::CubicHermite).ok());
  for (int i = 0; i < 1000; ++i) {
    double q[3];
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& ax = x.axes[k].axis;
      q[k] = ax.min + (ax.max - ax.min) * std::fmod(0.618034 * (i + 1) * (k + 1.7), 1.0);
    }
    double va = 0.0, vb = 0.0;
    REQUIRE(ga->sample(q, &va, nullptr) == csef::runtime::Status::Ok);
    REQUIRE(gb->sample(q, &vb, nullptr) == csef::runtime::Status::Ok);
    REQUIRE(std::fabs(va - vb) <= e * (1.0 + 3.0 / 4.0) * (1.0 + 1e-9));
  }
}

TEST_CASE("re-quantising a file records the new bound once", "[formats][quantize]") {
  TempDir dir;
  WriteOptions options;
  options.quantize_error = 1e-3;
  const std::string first = dir.file("a.h5"), second = dir.file("b.h5");
  REQUIRE(write_field(first, test::small_field(), options).ok());
  auto f = read_field(first);
  REQUIRE(f.ok());
  options.quantize_error = 1e-2;
  REQUIRE(write_field(second, f.value(), options).ok());
  auto g = read_field(second);
  REQUIRE(g.ok());
  int records = 0;
  for (const Attribute& a : g->attributes) records += a.name == "quantize_error";
  CHECK(records == 1);
  CHECK(std::get<double>(quantize_test_attribute(g.value(), "quantize_error")->value) == 1e-2);
}

TEST_CASE("a bad quantize_error is refused before anything is written", "[formats][quantize]") {
  TempDir dir;
  const double bad = GENERATE(-1e-3, std::nan(""), HUGE_VAL);
  WriteOptions options;
  options.quantize_error = bad;
  const std::string path = dir.file("f.h5");
  const auto r = write_field(path, test::small_field(), options);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() == path + ": quantize_error must be a finite number >= 0");
  CHECK(dir.entries().empty());
}
