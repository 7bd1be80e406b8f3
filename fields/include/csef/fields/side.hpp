// Side: which arm a model describes. A model with sides (kHasSides, kinematic_model.hpp)
// describes the right arm and obtains the left one by the sagittal mirror, y -> -y, of the
// body frame (x forward, y left, z up); the joint angles are the same on both sides.
#pragma once

#include <optional>
#include <string_view>

namespace csef::fields {

enum class Side { Right, Left };

/// "right" or "left" (the spelling of configs and file attributes).
constexpr std::string_view to_string(Side side) noexcept {
  return side == Side::Right ? "right" : "left";
}

/// The side named "right" or "left"; nullopt for anything else.
constexpr std::optional<Side> side_from_string(std::string_view name) noexcept {
  if (name == "right") return Side::Right;
  if (name == "left") return Side::Left;
  return std::nullopt;
}

}  // namespace csef::fields
