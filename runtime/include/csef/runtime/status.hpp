// Status carried by every runtime query result. The runtime never throws: a query that
// cannot be answered normally still returns defined (finite) outputs and says why here.
#pragma once

#include <cstdint>

namespace csef::runtime {

enum class Status : std::uint8_t {
  Ok = 0,                 ///< inside the grid: n-linear (or Hermite) interpolant and its gradient
  OutOfBounds = 1,        ///< outside the grid: clamped, value extended linearly (see docs/runtime.md)
  InvalidInput = 2,       ///< a NaN or infinite coordinate: value = grid maximum, gradient = 0
  DimensionMismatch = 3,  ///< the query's dimension differs from the grid's: value = 0, gradient = 0
  NotLoaded = 4,          ///< the grid is empty (default-constructed): value = 0, gradient = 0
};

/// Short stable name ("ok", "out_of_bounds", ...) used by the CLI and in logs.
constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::OutOfBounds: return "out_of_bounds";
    case Status::InvalidInput: return "invalid_input";
    case Status::DimensionMismatch: return "dimension_mismatch";
    case Status::NotLoaded: return "not_loaded";
  }
  return "unknown";
}

}  // namespace csef::runtime
