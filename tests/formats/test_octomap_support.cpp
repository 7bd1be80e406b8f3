#include "test_octomap_support.hpp"

#include <cmath>
#include <fstream>
#include <iterator>

#include "csef/formats/octomap_io.hpp"

namespace csef::formats::test {

FieldFile make_tsef(const TsefGrid& g, const ReachFn& reachable, const ValueFn& value,
                    float penalty) {
  FieldFile f;
  f.kind = "tsef";
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    AxisInfo ax;
    ax.name = names[a];
    ax.units = "m";
    ax.long_name = std::string(names[a]) + " in the shoulder frame";
    ax.axis.min = g.centre(a, 0);
    ax.axis.max = g.centre(a, g.n[static_cast<std::size_t>(a)] - 1);
    ax.axis.count = g.n[static_cast<std::size_t>(a)];
    f.axes.push_back(ax);
  }
  f.value.name = "value";
  f.value.units = "rad";
  f.value.long_name = "F_e";
  Layer reach;
  reach.name = kReachableLayer;
  reach.units = "1";
  reach.long_name = "reachable";
  for (int i = 0; i < g.n[0]; ++i) {
    for (int j = 0; j < g.n[1]; ++j) {
      for (int k = 0; k < g.n[2]; ++k) {
        const double x = g.centre(0, i), y = g.centre(1, j), z = g.centre(2, k);
        const bool r = reachable(x, y, z);
        f.value.data.push_back(r ? value(x, y, z) : penalty);
        reach.data.push_back(r ? 1.0f : 0.0f);
      }
    }
  }
  f.extra_layers.push_back(reach);
  return f;
}

bool in_block(const TsefGrid& g, double x, double y, double z) {
  auto ok = [&](double c) {
    const double k = std::floor(c / g.r);
    return k >= 0 && k <= 7;
  };
  return ok(x) && ok(y) && ok(z);
}

float smooth_value(double x, double y, double z) {
  return static_cast<float>(0.3 + 4.0 * x * x + 1.5 * y + 0.8 * std::sin(7.0 * z));
}

FieldFile sample_tsef(const TsefGrid& g) {
  return make_tsef(
      g,
      [g](double x, double y, double z) {
        return in_block(g, x, y, z) || x * x + y * y + z * z <= 0.2 * 0.2;
      },
      [g](double x, double y, double z) {
        return in_block(g, x, y, z) ? kBlockValue : smooth_value(x, y, z);
      },
      kPenalty);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace csef::formats::test
