// The colormap of the ColorOcTree (tree b) and the F_e quantisation shared by both trees.
// Viridis (matplotlib's perceptually uniform map, readable in greyscale and by colour-blind
// viewers) sampled at 11 anchors and interpolated linearly: close enough to the full map for
// a 3-D view, and simple to restate exactly in docs/octomap.md for other tools.
#include <array>
#include <cmath>
#include <cstdint>

#include "csef/formats/octomap_io.hpp"

namespace csef::formats {
namespace {

// viridis(t) at t = 0, 0.1, ..., 1 (matplotlib's hex values #440154 ... #fde725).
constexpr std::array<std::array<double, 3>, 11> kViridis{{
    {68, 1, 84},
    {72, 36, 117},
    {65, 68, 135},
    {53, 95, 141},
    {42, 120, 142},
    {33, 145, 140},
    {34, 168, 132},
    {68, 191, 112},
    {122, 209, 81},
    {189, 223, 38},
    {253, 231, 37},
}};

}  // namespace

std::array<std::uint8_t, 3> ergo_color(double value, double lo, double hi) noexcept {
  double t = 0.0;
  if (hi > lo && std::isfinite(value)) t = (value - lo) / (hi - lo);
  if (!(t > 0.0)) t = 0.0;  // also catches NaN from infinite ranges
  if (t > 1.0) t = 1.0;
  const double x = t * 10.0;
  const int i = x >= 10.0 ? 9 : static_cast<int>(x);
  const double f = x - i;
  std::array<std::uint8_t, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    const double a = kViridis[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
    const double b = kViridis[static_cast<std::size_t>(i) + 1][static_cast<std::size_t>(c)];
    rgb[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  }
  return rgb;
}

float quantize_ergo_value(float value, double quantum) noexcept {
  if (!(quantum > 0.0) || !std::isfinite(value)) return value;
  const double n = std::round(static_cast<double>(value) / quantum);
  if (!std::isfinite(n)) return value;  // quantum so small that value / quantum overflows
  return static_cast<float>(n * quantum);
}

}  // namespace csef::formats
