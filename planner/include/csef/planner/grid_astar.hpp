// A* over the task-space voxels of a TsefGraph (the TSEF baseline, after Merikh Nejadasl et
// al., IJRR 43(12), 2024): 8-connected in 2-D, 26-connected in 3-D, only reachable voxels,
// edge cost |p_v - p_u| + lambda * max(F_e(v), 0) (length in m plus the destination's
// ergonomic cost, as in that planner's "destination node score"), heuristic |p - p_goal|.
// Every edge costs at least its length, so the heuristic is admissible and consistent and
// the path found is optimal for the cost. F_e is clamped at 0 so a signed field (negative
// inside Omega) cannot make an edge cheaper than its length.
#pragma once

#include <cstddef>
#include <vector>

#include "csef/planner/tsef_graph.hpp"

namespace csef::planner {

struct AstarOptions {
  double lambda = 0.02;                  ///< m per weighted rad, >= 0: one 2 cm step per unit F_e
  std::size_t max_expansions = 1000000;  ///< iteration cap: nodes taken off the open list
};

enum class AstarStatus { Found, NoPath, MaxExpansions, InvalidInput };

struct AstarResult {
  AstarStatus status = AstarStatus::InvalidInput;
  std::vector<std::size_t> path;  ///< voxel indices start..goal when Found
  double cost = 0.0;              ///< total edge cost of the path (m)
  std::size_t expansions = 0;
};

/// The cost of the edge u -> v (neighbours); exposed so tests check the search, not it.
double edge_cost(const TsefGraph& graph, std::size_t u, std::size_t v, double lambda) noexcept;

/// Reusable search state (one per thread): the per-voxel arrays of a search, allocated at the
/// first search of a graph size and reused after.
class AstarSearch {
 public:
  /// start and goal are voxel indices; InvalidInput when either is out of range or the
  /// options are bad (validate the graph once beforehand); NoPath when either voxel is
  /// unreachable or the open list empties; MaxExpansions at the cap.
  AstarResult run(const TsefGraph& graph, std::size_t start, std::size_t goal,
                  const AstarOptions& options);

 private:
  std::vector<double> g_;
  std::vector<std::size_t> parent_;
  std::vector<std::uint8_t> closed_;
  std::vector<std::size_t> touched_;
};

}  // namespace csef::planner
