// ErgoOcTree and its registration with OctoMap's tree factory. Without registration
// AbstractOcTree::read() of an ErgoOcTree file fails with "not in store in classIDMapping"
// (octomap issues #199, #222).
#include "octomap_ergo_tree.hpp"

#include <algorithm>
#include <istream>
#include <new>
#include <ostream>

#include "csef/formats/octomap_io.hpp"

namespace csef::formats {

void ErgoOcTreeNode::updateOccupancyChildren() {
  setLogOdds(getMaxChildLogOdds());
  bool any = false;
  float best = 0.0f;
  if (children != nullptr) {
    for (int i = 0; i < 8; ++i) {
      if (children[i] == nullptr) continue;
      const float v = static_cast<const ErgoOcTreeNode*>(children[i])->ergo_;
      best = any ? std::min(best, v) : v;
      any = true;
    }
  }
  if (any) ergo_ = best;
}

std::istream& ErgoOcTreeNode::readData(std::istream& s) {
  s.read(reinterpret_cast<char*>(&value), sizeof(value));
  s.read(reinterpret_cast<char*>(&ergo_), sizeof(ergo_));
  return s;
}

std::ostream& ErgoOcTreeNode::writeData(std::ostream& s) const {
  s.write(reinterpret_cast<const char*>(&value), sizeof(value));
  s.write(reinterpret_cast<const char*>(&ergo_), sizeof(ergo_));
  return s;
}

ErgoOcTree::ErgoOcTree(double resolution_m)
    : octomap::OccupancyOcTreeBase<ErgoOcTreeNode>(resolution_m) {
  ergo_octree_member_init_.ensureLinking();
}

ErgoOcTree::~ErgoOcTree() = default;

std::string ErgoOcTree::getTreeType() const { return kErgoOcTreeType; }

ErgoOcTreeNode* ErgoOcTree::set_voxel(const octomap::OcTreeKey& key, float ergo) {
  ErgoOcTreeNode* leaf = setNodeValue(key, getClampingThresMaxLog(), /*lazy_eval=*/true);
  if (leaf != nullptr) leaf->set_ergo(ergo);
  return leaf;
}

void ErgoOcTree::ensure_registered() noexcept {
  // A function-local static: initialised exactly once even when called concurrently, or
  // from another library's static initializer before ergo_octree_member_init_ has run.
  static const bool registered = []() noexcept {
    try {
      auto* prototype = new ErgoOcTree(0.1);
      prototype->clearKeyRays();  // the prototype only ever create()s; free its ray buffers
      // The factory keeps the prototype for the life of the process (a map reachable from
      // a static pointer in liboctomap, so leak checkers do not report it).
      AbstractOcTree::registerTreeType(prototype);
      return true;
    } catch (...) {
      return false;  // out of memory at load time: reads will report the type as unknown
    }
  }();
  (void)registered;
}

ErgoOcTree::StaticMemberInitializer ErgoOcTree::ergo_octree_member_init_;

void ensure_ergo_octree_registered() noexcept { ErgoOcTree::ensure_registered(); }

}  // namespace csef::formats
