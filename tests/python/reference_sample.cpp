// reference_sample FILE.h5 MODE < points: the C++ runtime's lookup of each point (one line of
// comma-separated coordinates, hex floats accepted) through AnyGrid::sample, printed as hex
// floats "value,g1,...,gD,status" so the Python tests can require identical doubles.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "csef/formats/hdf5_io.hpp"

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: reference_sample FILE.h5 linear|hermite\n"), 2;
  auto file = csef::formats::read_field(argv[1]);
  if (!file) return std::fprintf(stderr, "%s\n", file.error().c_str()), 1;
  auto grid = csef::formats::to_runtime_grid(file.value());
  if (!grid) return std::fprintf(stderr, "%s\n", grid.error().c_str()), 1;
  if (std::string(argv[2]) == "hermite" &&
      !grid->set_interpolation(csef::runtime::Interpolation::CubicHermite))
    return std::fprintf(stderr, "no hermite\n"), 1;
  const auto d = static_cast<std::size_t>(grid->dim());
  std::string line;
  std::vector<double> q(d), g(d);
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string x;
    for (std::size_t i = 0; i < d && std::getline(in, x, ','); ++i)
      q[i] = std::strtod(x.c_str(), nullptr);
    double v = 0.0;
    const csef::runtime::Status s = grid->sample(q.data(), &v, g.data());
    std::printf("%a", v);
    for (double gi : g) std::printf(",%a", gi);
    std::printf(",%d\n", static_cast<int>(s));
  }
  return 0;
}
