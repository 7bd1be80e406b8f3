// Writes a small field with csef::formats, loads it into a csef::runtime grid and samples
// it, checking the n-linear lookup of a linear function is exact.
#include <cmath>
#include <cstdio>

#include "csef/formats/hdf5_io.hpp"
#include "csef/runtime/any_grid.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  csef::formats::FieldFile f;
  f.kind = "csef";
  f.axes = {{"q1", "rad", "first joint", {0.0, 1.0, 11}}, {"q2", "rad", "second joint", {-1.0, 1.0, 21}}};
  f.value.name = "value";
  f.value.units = "rad";
  f.value.long_name = "f";
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 21; ++j) f.value.data.push_back(static_cast<float>(2 * (i * 0.1) + (j * 0.1 - 1)));
  if (auto w = csef::formats::write_field(argv[1], f); !w) return std::puts(w.error().c_str()), 1;
  auto file = csef::formats::read_field(argv[1]);
  if (!file) return std::puts(file.error().c_str()), 1;
  auto grid = csef::formats::to_runtime_grid(file.value());
  if (!grid) return std::puts(grid.error().c_str()), 1;
  const double q[2] = {0.55, 0.25};
  double v = 0, g[2] = {0, 0};
  const auto s = grid->sample(q, &v, g);
  std::printf("value %.6f gradient %.6f %.6f status %s\n", v, g[0], g[1], csef::runtime::to_string(s));
  const bool ok = s == csef::runtime::Status::Ok && std::abs(v - 1.35) < 1e-5 &&
                  std::abs(g[0] - 2) < 1e-4 && std::abs(g[1] - 1) < 1e-4;
  return ok ? 0 : 1;
}
