// A minimal PNG encoder (8-bit RGB, zlib "stored" blocks, no compression library needed)
// and a perceptually ordered colormap, for field slices users would rather see than read.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::cli {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major from the top row, 3 bytes per pixel

  RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
  void set(int x, int y, std::array<std::uint8_t, 3> c) {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    rgb[i] = c[0];
    rgb[i + 1] = c[1];
    rgb[i + 2] = c[2];
  }
};

/// Writes `image` as a PNG file. Errors name the path.
Result<void> write_png(const std::string& path, const RgbImage& image);

/// Viridis-like colormap: t in [0, 1] from dark purple (low) through teal to yellow (high);
/// t outside is clamped. Piecewise linear through 9 control points of matplotlib's viridis.
std::array<std::uint8_t, 3> viridis(double t) noexcept;

}  // namespace csef::cli
