// write_color_octree: tree (b), a stock octomap::ColorOcTree for octovis and OctoMap's tools
// (they know OcTree and ColorOcTree, not csef::ErgoOcTree). The colour is the only carrier
// of F_e here, so the colormap range is stated in a header comment and in the stats.
#include <octomap/ColorOcTree.h>

#include <algorithm>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "csef/formats/octomap_io.hpp"
#include "octomap_ot_file.hpp"
#include "octomap_text.hpp"
#include "octomap_voxels.hpp"

namespace csef::formats {
namespace {

using octomap::ColorOcTree;
using octomap::ColorOcTreeNode;

// ColorOcTree::prune() would merge eight occupied children of different colours (its
// isNodeCollapsible compares occupancy only) and paint the result with their average,
// blurring the field. This prunes bottom-up only where occupancy AND colour are equal, then
// lets ColorOcTree::pruneNode do the collapse (whose average of equal colours is that colour).
void prune_equal_colors(ColorOcTree& tree, ColorOcTreeNode* node) {
  if (!tree.nodeHasChildren(node)) return;
  for (unsigned i = 0; i < 8; ++i) {
    if (tree.nodeChildExists(node, i)) prune_equal_colors(tree, tree.getNodeChild(node, i));
  }
  for (unsigned i = 0; i < 8; ++i) {
    if (!tree.nodeChildExists(node, i)) return;
    const ColorOcTreeNode* c = tree.getNodeChild(node, i);
    if (tree.nodeHasChildren(c)) return;
  }
  const ColorOcTreeNode* first = tree.getNodeChild(node, 0);
  for (unsigned i = 1; i < 8; ++i) {
    const ColorOcTreeNode* c = tree.getNodeChild(node, i);
    if (!(c->getValue() == first->getValue() && c->getColor() == first->getColor())) return;
  }
  tree.pruneNode(node);
}

}  // namespace

Result<void> write_color_octree(const std::string& path, const FieldFile& tsef,
                                const OctreeOptions& options, OctreeStats* stats) {
  try {
    auto in = detail::check_tsef_for_octree(tsef, options);
    if (!in) return make_error(path + ": " + in.error());
    const detail::VoxelBox& box = in->box;

    // The colormap range: the quantised reachable values (unreachable penalties excluded,
    // they would squash the reachable colours into one end of the map).
    float lo = 0.0f;
    float hi = 0.0f;
    bool any = false;
    for (std::size_t idx = 0; idx < in->value->size(); ++idx) {
      if ((*in->reachable)[idx] != 1.0f) continue;
      const float v = quantize_ergo_value((*in->value)[idx], options.quantum);
      lo = any ? std::min(lo, v) : v;
      hi = any ? std::max(hi, v) : v;
      any = true;
    }

    ColorOcTree tree(box.resolution);
    const float occupied = tree.getClampingThresMaxLog();
    std::size_t idx = 0;
    for (int i = 0; i < box.count[0]; ++i) {
      for (int j = 0; j < box.count[1]; ++j) {
        for (int k = 0; k < box.count[2]; ++k, ++idx) {
          if ((*in->reachable)[idx] != 1.0f) continue;
          const float v = quantize_ergo_value((*in->value)[idx], options.quantum);
          const octomap::OcTreeKey key(static_cast<octomap::key_type>(box.first_key[0] + i),
                                       static_cast<octomap::key_type>(box.first_key[1] + j),
                                       static_cast<octomap::key_type>(box.first_key[2] + k));
          // Lazy: a non-lazy update would prune (by occupancy only) before the colours exist.
          ColorOcTreeNode* leaf = tree.setNodeValue(key, occupied, /*lazy_eval=*/true);
          if (leaf == nullptr) {
            return make_error(path + ": cannot insert the voxel of node " + std::to_string(idx));
          }
          const auto rgb = ergo_color(v, lo, hi);
          leaf->setColor(rgb[0], rgb[1], rgb[2]);
        }
      }
    }
    if (options.prune && tree.getRoot() != nullptr) prune_equal_colors(tree, tree.getRoot());
    tree.updateInnerOccupancy();  // inner nodes: max child occupancy, average child colour

    const std::vector<std::string> comments{
        "csef: task-space ergonomic field F_e as colour; occupied = reachable, unknown = "
        "unreachable",
        "csef: colour = viridis(F_e) over [" + detail::octo_fmt(lo) + ", " + detail::octo_fmt(hi) +
            "] rad (dark purple = low, yellow = high); F_e quantum " +
            detail::octo_fmt(options.quantum) + " rad"};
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
