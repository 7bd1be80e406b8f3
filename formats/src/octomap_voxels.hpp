// The bridge from a "tsef" FieldFile to OctoMap voxels: the input checks shared by both
// writers and the alignment rule that maps grid node i of an axis to an OctoMap key exactly.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "csef/formats/field_file.hpp"
#include "csef/formats/octomap_io.hpp"
#include "csef/runtime/result.hpp"

namespace csef::formats::detail {

/// OctoMap's key offset: key = k + 32768 for the voxel with centre (k + 0.5) r.
inline constexpr int kOctreeKeyOffset = 32768;
/// Range of k that fits the 16-bit keys (key 0 .. 65535).
inline constexpr int kOctreeMinK = -32768;
inline constexpr int kOctreeMaxK = 32767;
/// Relative tolerance (of r) of the alignment checks.
inline constexpr double kAlignmentTolerance = 1e-6;

/// The voxel box a 3-D grid occupies: node i of axis a is the voxel with
/// key = first_key[a] + i, centre (first_key[a] + i - 32768 + 0.5) * resolution.
struct VoxelBox {
  double resolution = 0.0;                   ///< r (m), the common node spacing
  std::array<std::uint16_t, 3> first_key{};  ///< OctoMap key of node 0, per axis
  std::array<int, 3> count{};                ///< nodes per axis
};

/// A validated TSEF ready to become voxels.
struct TsefVoxels {
  VoxelBox box;
  const std::vector<float>* value = nullptr;      ///< F_e per node (row-major, x slowest)
  const std::vector<float>* reachable = nullptr;  ///< 1.0 / 0.0 per node
  std::size_t reachable_count = 0;                ///< nodes with reachable == 1
};

/// The alignment rule (docs/octomap.md): the three axes share one spacing h within 1e-6 h,
/// the first and last node of each axis lie at (k + 0.5) h within 1e-6 h, and k stays in
/// [-32768, 32767]. The error, without a path, names the axis.
Result<VoxelBox> voxel_box(const std::vector<AxisInfo>& axes);

/// Every check the writers make before touching the disk: validate_field, kind "tsef",
/// 3 axes, the `reachable` layer (1 component, values 0 or 1, at least one 1), the quantum,
/// and voxel_box. Errors without a path. `tsef` must outlive the result (it points into it).
Result<TsefVoxels> check_tsef_for_octree(const FieldFile& tsef, const OctreeOptions& options);

}  // namespace csef::formats::detail
