// Uses the installed package: builds a runtime grid from memory and samples it (every
// install), then, when csef::formats is installed, writes a small field file, loads it into
// a runtime grid and samples that. The n-linear lookup of a linear function is exact, so
// the checks are tight; the installed version header must match the package's version.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "csef/runtime/any_grid.hpp"
#include "csef/runtime/version.hpp"
#if CONSUMER_HAS_FORMATS
#include "csef/formats/hdf5_io.hpp"
#endif

namespace {

// f(q1, q2) = 2 q1 + q2 on q1 in [0, 1] (11 nodes), q2 in [-1, 1] (21 nodes).
std::vector<float> linear_values() {
  std::vector<float> v;
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 21; ++j) v.push_back(static_cast<float>(2 * (i * 0.1) + (j * 0.1 - 1)));
  return v;
}

// True when the grid answers f(0.55, 0.25) = 1.35 with gradient (2, 1).
bool check_grid(const char* what, const csef::runtime::AnyGrid& grid) {
  const double q[2] = {0.55, 0.25};
  double v = 0, g[2] = {0, 0};
  const auto s = grid.sample(q, &v, g);
  std::printf("%s: value %.6f gradient %.6f %.6f status %s\n", what, v, g[0], g[1],
              csef::runtime::to_string(s));
  return s == csef::runtime::Status::Ok && std::abs(v - 1.35) < 1e-5 && std::abs(g[0] - 2) < 1e-4 &&
         std::abs(g[1] - 1) < 1e-4;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::printf("csef %s (package %s)\n", csef::kVersion, CSEF_PACKAGE_VERSION);
  if (std::strcmp(csef::kVersion, CSEF_PACKAGE_VERSION) != 0) return 1;

  auto memory = csef::runtime::AnyGrid::create({{0.0, 1.0, 11}, {-1.0, 1.0, 21}}, linear_values());
  if (!memory) return std::puts(memory.error().c_str()), 1;
  if (!check_grid("runtime grid", memory.value())) return 1;

#if CONSUMER_HAS_FORMATS
  csef::formats::FieldFile f;
  f.kind = "csef";
  f.axes = {{"q1", "rad", "first joint", {0.0, 1.0, 11}},
            {"q2", "rad", "second joint", {-1.0, 1.0, 21}}};
  f.value.name = "value";
  f.value.units = "rad";
  f.value.long_name = "f";
  f.value.data = linear_values();
  if (auto w = csef::formats::write_field(argv[1], f); !w) return std::puts(w.error().c_str()), 1;
  auto file = csef::formats::read_field(argv[1]);
  if (!file) return std::puts(file.error().c_str()), 1;
  auto grid = csef::formats::to_runtime_grid(file.value());
  if (!grid) return std::puts(grid.error().c_str()), 1;
  if (!check_grid("file grid", grid.value())) return 1;
#else
  std::puts("csef::formats not installed: file round trip skipped");
#endif
  return 0;
}
