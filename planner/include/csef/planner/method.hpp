// Method: the one planner choice of the toolkit -- which planner produces a human path. Table I
// compares Csef, Tsef and Ptp (`csef plan --planner`, `csef experiment table1`); the
// closed-loop trials run Csef, Ptp and CsefOnline (`simulate.methods`; csef::sim).
#pragma once

namespace csef::planner {

enum class Method {
  Csef = 0,        ///< the CSEF planners (Case 2 potential field; bimanual for two arms)
  Ptp = 1,         ///< the point-to-point minimum-jerk baseline
  CsefOnline = 2,  ///< the CSEF online step, replanned every control tick (csef::sim)
  Tsef = 3,        ///< the TSEF A* baseline over the task-space voxels
};

/// "csef", "ptp", "csef_online", "tsef": the names in files, tables and options.
constexpr const char* to_string(Method m) noexcept {
  switch (m) {
    case Method::Csef:
      return "csef";
    case Method::Ptp:
      return "ptp";
    case Method::CsefOnline:
      return "csef_online";
    case Method::Tsef:
      return "tsef";
  }
  return "unknown";
}

}  // namespace csef::planner
