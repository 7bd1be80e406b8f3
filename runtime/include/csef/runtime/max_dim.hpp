// kMaxDim: the largest dimension of a csef field, the one limit every layer shares (a
// Grid<D>, an HDF5 field file's axis count, a kinematic model's joint count).
#pragma once

namespace csef::runtime {

/// Grids, field files and joint vectors have 1 to kMaxDim axes. 7 covers a human arm with
/// its wrist and a 7-DoF robot arm; Grid<D> is instantiated for every D up to it.
inline constexpr int kMaxDim = 7;

}  // namespace csef::runtime
