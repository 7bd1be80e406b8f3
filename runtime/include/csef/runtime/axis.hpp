// One regular grid axis: `count` nodes evenly spaced from `min` to `max` (inclusive).
#pragma once

#include <cmath>

namespace csef::runtime {

struct Axis {
  double min = 0.0;  ///< first node coordinate (rad for joint axes, m for task-space axes)
  double max = 1.0;  ///< last node coordinate, > min
  int count = 2;     ///< number of nodes, >= 2

  /// Node spacing h = (max - min) / (count - 1), same unit as min/max.
  constexpr double spacing() const noexcept { return (max - min) / static_cast<double>(count - 1); }
  /// Coordinate of node i.
  constexpr double node(int i) const noexcept { return min + spacing() * static_cast<double>(i); }
  /// True when finite, max > min and count >= 2.
  bool valid() const noexcept {
    return std::isfinite(min) && std::isfinite(max) && max > min && count >= 2;
  }
};

}  // namespace csef::runtime
