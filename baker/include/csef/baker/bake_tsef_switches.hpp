// Branch-switch voxels of a baked TSEF: where the best IK branch changes, F_e has a kink
// (it is the lower envelope of the per-branch minima) and q* jumps, so neither the
// interpolated value nor its gradient should be trusted there. The inspection CLI reports
// these voxels.
#pragma once

#include <cstdint>
#include <vector>

#include "csef/baker/bake_tsef.hpp"

namespace csef::baker {

struct BranchSwitchOptions {
  double value_margin = 0.05;  ///< flag when runner_up - value < this (weighted rad)
  double q_jump = 0.5;         ///< flag when q* of an axis neighbour differs by more (rad)
};

/// One flag per voxel (1 = branch switch): a reachable voxel whose best and runner-up
/// values are within value_margin, or with a reachable axis neighbour (2 d neighbours)
/// whose best branch differs or whose q* differs by more than q_jump in some joint.
/// Unreachable voxels are never flagged.
std::vector<std::uint8_t> flag_branch_switches(const TsefBake& bake,
                                               const BranchSwitchOptions& options = {});

}  // namespace csef::baker
