// 01 load_and_query: load a baked field file and look points up in it.
//
//   01_load_and_query FIELD.h5 [q1,q2,... ...]
//
// Loading (reading, validating, building the grid) allocates and may fail, so it is done
// once, at start-up, and every failure is one line. Queries are noexcept, allocate nothing
// and always answer: their status says whether the point was inside the grid.
// Without query points, the centre of the grid is looked up.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "csef/formats/hdf5_io.hpp"
#include "csef/runtime/any_grid.hpp"

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: 01_load_and_query FIELD.h5 [q,...]\n"), 2;

  // Load once: read_field validates the whole file (schema, axes, checksums).
  auto file = csef::formats::read_field(argv[1]);
  if (!file) return std::fprintf(stderr, "%s\n", file.error().c_str()), 1;
  auto grid = csef::formats::to_runtime_grid(file.value());
  if (!grid) return std::fprintf(stderr, "%s: %s\n", argv[1], grid.error().c_str()), 1;
  const int d = grid->dim();
  std::printf("%s: kind %s, %d axes", argv[1], file->kind.c_str(), d);
  for (const auto& a : file->axes)
    std::printf("; %s [%g, %g] %s x %d", a.name.c_str(), a.axis.min, a.axis.max, a.units.c_str(),
                a.axis.count);
  std::printf("\n");

  // The query points: from the command line ("0.5,-0.3"), or the grid's centre.
  std::vector<std::vector<double>> points;
  for (int i = 2; i < argc; ++i) {
    std::vector<double> q;
    std::stringstream s(argv[i]);
    for (std::string x; std::getline(s, x, ',');) {
      char* end = nullptr;
      q.push_back(std::strtod(x.c_str(), &end));
      if (x.empty() || *end != '\0')
        return std::fprintf(stderr, "query '%s': '%s' is not a number\n", argv[i], x.c_str()), 2;
    }
    points.push_back(q);
  }
  if (points.empty()) {
    std::vector<double> centre;
    for (const auto& a : grid->axes()) centre.push_back(0.5 * (a.min + a.max));
    points.push_back(centre);
  }

  // Query: value (field units) and gradient (field units per axis unit) from one call.
  for (const auto& q : points) {
    double value = 0.0;
    std::vector<double> gradient(static_cast<std::size_t>(d));
    // The checked overload: a point of the wrong size answers dimension_mismatch.
    const auto status = grid->sample(q, &value, gradient);
    std::printf("f_e = %.6f  gradient", value);
    for (double g : gradient) std::printf(" %.6f", g);
    std::printf("  status %s\n", csef::runtime::to_string(status));
  }
  return 0;
}
