// GridSpec: the regular sampling grid of a bake, spanning the joint limits (or a task-space
// box) with per-axis point counts. Node order is row-major, axis 0 slowest, which is the
// order of the runtime grid and of the HDF5 datasets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "csef/fields/joint_vector.hpp"
#include "csef/runtime/axis.hpp"
#include "csef/runtime/result.hpp"

namespace csef::baker {

struct GridSpec {
  std::vector<runtime::Axis> axes;  ///< 1..7 axes

  int dim() const noexcept { return static_cast<int>(axes.size()); }
  /// Product of the counts (saturates at UINT64_MAX rather than overflowing).
  std::uint64_t node_count() const noexcept;
  /// Coordinates of node `index` (axis units), written to q[0..dim()).
  void node(std::uint64_t index, double* q) const noexcept;
  /// Spacing of every axis.
  std::vector<double> spacing() const;
};

/// A grid from lower[i] to upper[i] (axis units) with counts[i] >= 2 nodes per axis.
/// Errors name the axis: mismatched sizes, 0 or more than 7 axes, count < 2, lower >= upper,
/// non-finite bounds.
Result<GridSpec> make_grid(const fields::JointVector& lower, const fields::JointVector& upper,
                           const std::vector<int>& counts);

/// Bytes a bake of `spec` allocates for `floats_per_node` float32 outputs per node.
std::uint64_t estimate_bytes(const GridSpec& spec, int floats_per_node) noexcept;

/// "1.5 GiB" style formatting of a byte count, for messages.
std::string format_bytes(std::uint64_t bytes);

/// The one memory bound of every bake: an error "grid: 2.1 GiB needed for 1000 nodes,
/// max_memory allows 1.0 GiB" when `need` bytes exceed `max_memory`; `what` names the
/// grid's nodes ("nodes", "voxels"). Checked before anything is allocated.
Result<void> check_memory(std::uint64_t need, const GridSpec& grid, const char* what,
                          std::uint64_t max_memory);

}  // namespace csef::baker
