#pragma once
// The mathematical constants the field, model and planner sources share: one definition of
// each, so that any set of those sources can be compiled as one translation unit (the CI's
// unity build) without two files defining the same name.
#include <limits>
#include <numbers>

namespace csef::fields {

inline constexpr double kPi = std::numbers::pi;                          // rad
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;                 // rad
inline constexpr double kInf = std::numeric_limits<double>::infinity();  // "no value yet"

}  // namespace csef::fields
