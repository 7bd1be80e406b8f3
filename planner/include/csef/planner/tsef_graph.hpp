// TsefGraph: what the TSEF baseline planner needs of a baked TSEF (docs/tsef.md), as plain
// arrays -- the task-space voxel grid, F_e, reachability and q* per voxel -- so the planner
// needs no file format. apps/ builds it from a TSEF file's layers or an in-memory bake.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/tsef_gradient.hpp"
#include "csef/runtime/axis.hpp"
#include "csef/runtime/result.hpp"

namespace csef::planner {

struct TsefGraph {
  std::vector<runtime::Axis> axes;      ///< 2 or 3 task-space axes (m, task frame), row-major nodes
  int dof = 0;                          ///< joints per voxel in q_star
  std::vector<float> value;             ///< F_e per voxel (weighted rad)
  std::vector<std::uint8_t> reachable;  ///< 1 reachable, 0 not
  std::vector<float> q_star;            ///< dof per voxel (rad), the voxel's ergonomic projection

  int dim() const noexcept { return static_cast<int>(axes.size()); }
  std::size_t voxel_count() const noexcept;
  /// Centre of voxel i (m).
  fields::TaskVector point(std::size_t i) const noexcept;
  /// q* of voxel i (rad).
  fields::JointVector q(std::size_t i) const noexcept;
  /// The voxel nearest to p (m; clamped into the grid); p must have dim() finite entries.
  std::size_t nearest(const fields::TaskVector& p) const noexcept;
};

/// Checks the graph: 2 or 3 valid axes, dof 1..7, layer sizes = voxels (x dof), finite
/// values. An error is one line naming the fault.
Result<void> validate(const TsefGraph& graph);

/// The graph of a baked TSEF from its layers as a file stores them (docs/tsef.md): `value`
/// (F_e per voxel, weighted rad), `reachable` (1 or 0 per voxel, any non-zero counts as 1)
/// and `q_star` (dof per voxel, rad) on `axes` (m), validated. Errors as validate().
Result<TsefGraph> make_tsef_graph(std::vector<runtime::Axis> axes, std::vector<float> value,
                                  const std::vector<float>& reachable, std::vector<float> q_star,
                                  int dof);

}  // namespace csef::planner
