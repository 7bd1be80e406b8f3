// write_ergo_octree: tree (a). Only reachable voxels become leaves, so unreachable space is
// OctoMap's "unknown" and costs no memory; F_e is quantised first so that uniform octants
// compare equal and prune (OctoMap prunes only children that are == to each other).
#include <algorithm>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "csef/formats/octomap_io.hpp"
#include "octomap_ergo_tree.hpp"
#include "octomap_ot_file.hpp"
#include "octomap_text.hpp"
#include "octomap_voxels.hpp"

namespace csef::formats {

Result<void> write_ergo_octree(const std::string& path, const FieldFile& tsef,
                               const OctreeOptions& options, OctreeStats* stats) {
  try {
    auto in = detail::check_tsef_for_octree(tsef, options);
    if (!in) return make_error(path + ": " + in.error());
    const detail::VoxelBox& box = in->box;

    ErgoOcTree tree(box.resolution);
    float lo = 0.0f;
    float hi = 0.0f;
    bool any = false;
    std::size_t idx = 0;
    for (int i = 0; i < box.count[0]; ++i) {
      for (int j = 0; j < box.count[1]; ++j) {
        for (int k = 0; k < box.count[2]; ++k, ++idx) {
          if ((*in->reachable)[idx] != 1.0f) continue;
          const float v = quantize_ergo_value((*in->value)[idx], options.quantum);
          const octomap::OcTreeKey key(static_cast<octomap::key_type>(box.first_key[0] + i),
                                       static_cast<octomap::key_type>(box.first_key[1] + j),
                                       static_cast<octomap::key_type>(box.first_key[2] + k));
          if (tree.set_voxel(key, v) == nullptr) {
            return make_error(path + ": cannot insert the voxel of node " + std::to_string(idx));
          }
          lo = any ? std::min(lo, v) : v;
          hi = any ? std::max(hi, v) : v;
          any = true;
        }
      }
    }
    if (options.prune) tree.prune();
    tree.updateInnerOccupancy();  // inner nodes: max child occupancy, min child F_e

    const std::vector<std::string> comments{
        "csef: task-space ergonomic field F_e (rad) on occupied leaves (reachable voxels); "
        "unknown = unreachable",
        "csef: F_e quantum " + detail::octo_fmt(options.quantum) +
            " rad; inner nodes hold the minimum F_e of their children",
        "csef: F_e range [" + detail::octo_fmt(lo) + ", " + detail::octo_fmt(hi) + "] rad"};
    auto bytes = detail::write_ot_file(path, tree, comments);
    if (!bytes) return make_error(bytes.error());
    detail::fill_write_stats(tree, in->reachable_count, *bytes, lo, hi, stats);
    return {};
  } catch (const std::bad_alloc&) {
    return make_error(path + ": out of memory while building the octree");
  } catch (const std::exception& e) {
    return make_error(path + ": " + e.what());
  } catch (...) {
    return make_error(path + ": unexpected error while writing the octree");
  }
}

}  // namespace csef::formats
