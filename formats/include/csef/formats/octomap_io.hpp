// OctoMap output and input for the task-space ergonomic field (TSEF), see docs/octomap.md.
// Two trees are written from a 3-D "tsef" FieldFile (axes x, y, z in m, shoulder frame; a
// `value` layer F_e in rad; an extra layer `reachable`, 1 = reachable, 0 = not):
//  (a) a csef::ErgoOcTree (.ot): reachable voxels are occupied leaves carrying the
//      quantised F_e; it reads back into a FieldFile / runtime grid;
//  (b) a stock octomap::ColorOcTree (.ot) coloured by a viridis colormap of F_e, for octovis.
// OctoMap stays private to csef::formats: no OctoMap type appears here. Nothing here throws;
// every failure is a Result error of one line, "<path>: <what>".
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "csef/formats/field_file.hpp"
#include "csef/formats/schema.hpp"
#include "csef/runtime/any_grid.hpp"
#include "csef/runtime/result.hpp"

namespace csef::formats {

/// OctoMap tree type name (the "id" line of the .ot header) of tree (a).
inline constexpr const char* kErgoOcTreeType = "csef::ErgoOcTree";
/// Name of the extra layer holding the reachability mask (1 component, 1.0 or 0.0): the
/// schema's name.
inline constexpr const char* kReachableLayer = schema::kReachableLayer;
/// Default F_e quantum (rad): stored values are multiples of it, so that uniform octants
/// compare equal and prune.
inline constexpr double kDefaultErgoQuantum = 1e-3;
/// Default cap on the voxels read_ergo_octree expands into a dense grid (2^27 voxels: two
/// float layers of 512 MiB each), so that a small file cannot demand gigabytes.
inline constexpr std::uint64_t kDefaultMaxOctreeVoxels = std::uint64_t{1} << 27;

struct OctreeOptions {
  /// F_e quantum q (rad), finite and >= 0: each reachable value v is stored as the float
  /// nearest to round(v / q) * q. 0 stores v unchanged (uniform octants then prune only
  /// where the floats are bit-identical). The colour tree quantises before colouring.
  double quantum = kDefaultErgoQuantum;
  /// Collapse octants whose eight children are equal leaves (lossless on the quantised
  /// values; smaller files, fewer nodes for octovis to draw).
  bool prune = true;
};

/// What a tree holds, for `csef inspect` and for the write functions' callers.
struct OctreeStats {
  std::string tree_type;         ///< "csef::ErgoOcTree", "ColorOcTree" or "OcTree"
  double resolution = 0.0;       ///< voxel edge r (m)
  std::uint64_t voxels = 0;      ///< finest-level voxels covered by leaves (= leaves unpruned)
  std::uint64_t leaves = 0;      ///< leaves stored (after pruning)
  std::uint64_t nodes = 0;       ///< all nodes stored (inner nodes + leaves)
  std::uint64_t file_bytes = 0;  ///< size of the .ot file (bytes)
  /// F_e range (rad) of the leaves: for an ErgoOcTree the stored values; for a ColorOcTree
  /// written by write_color_octree the colormap range [value_min, value_max] (recorded in a
  /// header comment). False when unknown (e.g. a ColorOcTree from another tool).
  bool has_value_range = false;
  float value_min = 0.0f;  ///< rad
  float value_max = 0.0f;  ///< rad
  /// The header's csef_checksum line (over id, size, res and the node data) was present and
  /// matched; a tree without one (from another tool) is read unchecked, but in a tree csef
  /// wrote (an ErgoOcTree, or a "csef..." header comment) the line is required
  /// (docs/octomap.md).
  bool checksum_verified = false;
};

/// Writes tree (a), a csef::ErgoOcTree, atomically (temporary file in the same directory,
/// then rename(); `path` is untouched on failure). Every node with reachable == 1 becomes
/// an occupied leaf (log-odds = the clamping maximum, p = 0.971) at resolution r = the grid
/// spacing, carrying its quantised F_e; unreachable nodes are left out (unknown space).
/// Inner nodes carry the maximum child occupancy and the minimum child F_e. Fails, before
/// touching the disk, when validate_field fails, kind is not "tsef", the field is not 3-D,
/// `reachable` is missing / not 1 component / not 0 or 1, no node is reachable, the quantum
/// is invalid, or the axes are not aligned to OctoMap voxels: x, y and z must share one
/// spacing h (within 1e-6 h, it becomes r), every node must sit at a voxel centre
/// (k + 0.5) h (within 1e-6 h, k integer) and k must fit OctoMap's 16-bit keys
/// (-32768 <= k <= 32767, key = k + 32768); the error names the axis. Then fails on I/O
/// errors. Fills `stats` (when not null) on success. Not real-time safe.
Result<void> write_ergo_octree(const std::string& path, const FieldFile& tsef,
                               const OctreeOptions& options = {}, OctreeStats* stats = nullptr);

/// Writes tree (b), a stock octomap::ColorOcTree (.ot with colours, opened by octovis),
/// atomically. Same voxels and checks as write_ergo_octree; each occupied leaf is coloured
/// ergo_color(F_e quantised, lo, hi) with [lo, hi] the range of the quantised reachable F_e
/// (returned in `stats` and written as a header comment). Octants prune only where
/// occupancy and colour are equal (ColorOcTree::pruneNode would merge differing colours).
Result<void> write_color_octree(const std::string& path, const FieldFile& tsef,
                                const OctreeOptions& options = {}, OctreeStats* stats = nullptr);

/// Reads tree (a) into a dense "tsef" FieldFile over the bounding box of the tree's leaves at
/// resolution r (node coordinates (k + 0.5) r; an axis with a single voxel is padded by one
/// unknown voxel, since field axes need 2 nodes). Pruned leaves are expanded into all their
/// voxels. Occupied leaves give value = F_e and reachable = 1; unknown voxels (and free
/// leaves, which csef never writes) give value = `penalty` and reachable = 0.
/// Axes x, y, z (m); layers value (rad) and reachable. Errors name the path and the fault:
/// missing or unreadable file, not an .ot file (or an occupancy-only .bt), wrong tree type
/// (e.g. an OcTree or ColorOcTree), truncated or damaged node data, an empty tree, a box of
/// more than `max_voxels` voxels, a non-finite penalty or stored value. Never throws.
Result<FieldFile> read_ergo_octree(const std::string& path, float penalty,
                                   std::uint64_t max_voxels = kDefaultMaxOctreeVoxels);

/// read_ergo_octree followed by to_runtime_grid (the value layer on the x, y, z axes).
Result<runtime::AnyGrid> read_ergo_octree_grid(const std::string& path, float penalty,
                                               std::uint64_t max_voxels = kDefaultMaxOctreeVoxels);

/// Reads only the header and the node structure of an .ot file of type csef::ErgoOcTree,
/// ColorOcTree or OcTree (no tree is built). Errors as read_ergo_octree for missing, non-.ot,
/// truncated and damaged files; other tree types are an error (unknown node size).
Result<OctreeStats> octree_stats(const std::string& path);

/// The documented colormap of tree (b): viridis, piecewise linear between 11 anchors at
/// t = 0, 0.1, ..., 1 with t = (value - lo) / (hi - lo) clamped to [0, 1] (t = 0 when
/// hi <= lo), each channel rounded to the nearest integer. Returns {r, g, b}.
std::array<std::uint8_t, 3> ergo_color(double value, double lo, double hi) noexcept;

/// The F_e quantisation of both trees: the float nearest to round(value / quantum) *
/// quantum (halfway cases away from zero); `value` itself when quantum == 0. Idempotent.
float quantize_ergo_value(float value, double quantum) noexcept;

/// Registers csef::ErgoOcTree with octomap::AbstractOcTree's factory, so that
/// octomap::AbstractOcTree::read() of a tree (a) file returns an ErgoOcTree. Runs on its own
/// when csef_formats is loaded (a static initializer, as octomap's ColorOcTree does); call it
/// before AbstractOcTree::read() in code that must not rely on load order (e.g. static
/// builds, where an unreferenced initializer may be dropped by the linker). Idempotent and
/// thread-safe.
void ensure_ergo_octree_registered() noexcept;

}  // namespace csef::formats
