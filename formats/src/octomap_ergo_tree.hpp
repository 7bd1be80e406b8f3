// csef::formats::ErgoOcTree: an OctoMap occupancy tree whose nodes also carry the
// ergonomic value F_e (rad) of the task-space ergonomic field. Tree (a) of docs/octomap.md.
// Private to csef_formats (OctoMap must not reach the public headers); the tests include it
// to dynamic_cast what octomap::AbstractOcTree::read returns.
#pragma once

#include <octomap/OcTreeNode.h>
#include <octomap/OccupancyOcTreeBase.h>

#include <iosfwd>
#include <string>

namespace csef::formats {

/// Node payload: OctoMap's occupancy log-odds (float) plus F_e (float, rad). In the .ot node
/// stream it is 8 bytes, log-odds then F_e, each a host-order (little-endian on x86-64)
/// IEEE-754 binary32. For a leaf F_e is the quantised field value; for an inner node it is
/// the minimum over its children (the best ergonomics reachable inside the octant).
class ErgoOcTreeNode : public octomap::OcTreeNode {
 public:
  ErgoOcTreeNode() = default;
  // Deep copy, as OctoMap's own node types do (the base copies the children).
  ErgoOcTreeNode(const ErgoOcTreeNode& rhs) : octomap::OcTreeNode(rhs), ergo_(rhs.ergo_) {}
  ErgoOcTreeNode& operator=(const ErgoOcTreeNode&) = delete;

  /// Pruning collapses eight children only when they compare equal here, which is why the
  /// writers quantise F_e: a float payload of a smooth field would never prune.
  bool operator==(const ErgoOcTreeNode& rhs) const {
    return rhs.value == value && rhs.ergo_ == ergo_;
  }

  /// Used by OctoMap when it prunes (parent takes child 0's data) or expands.
  void copyData(const ErgoOcTreeNode& from) {
    octomap::OcTreeNode::copyData(from);
    ergo_ = from.ergo_;
  }

  /// F_e (rad).
  float ergo() const noexcept { return ergo_; }
  void set_ergo(float ergo_rad) noexcept { ergo_ = ergo_rad; }

  /// Inner-node summary, called by updateInnerOccupancy(): the maximum child occupancy
  /// (OctoMap's conservative rule) and the minimum child F_e. Hides OcTreeNode's version,
  /// which OctoMap's templates call on the concrete node type.
  void updateOccupancyChildren();

  // .ot node I/O (8 bytes, see above).
  std::istream& readData(std::istream& s);
  std::ostream& writeData(std::ostream& s) const;

 private:
  float ergo_ = 0.0f;
};

/// The tree of ErgoOcTreeNode, type name kErgoOcTreeType ("csef::ErgoOcTree"), registered
/// with octomap::AbstractOcTree's factory so that AbstractOcTree::read() returns one.
class ErgoOcTree : public octomap::OccupancyOcTreeBase<ErgoOcTreeNode> {
 public:
  /// resolution_m: voxel edge r (m).
  explicit ErgoOcTree(double resolution_m);
  ~ErgoOcTree() override;  // out of line: anchors the vtable and typeinfo in csef_formats

  /// Virtual constructor used by OctoMap's factory.
  ErgoOcTree* create() const override { return new ErgoOcTree(resolution); }
  std::string getTreeType() const override;

  /// Marks the finest-level voxel `key` occupied (log-odds = the clamping maximum) with F_e
  /// `ergo` (rad). Lazy: inner nodes are neither updated nor pruned; call prune() and
  /// updateInnerOccupancy() when all voxels are set. Returns the leaf.
  ErgoOcTreeNode* set_voxel(const octomap::OcTreeKey& key, float ergo);

  /// Registers a prototype with AbstractOcTree (once per process; thread-safe).
  static void ensure_registered() noexcept;

 private:
  // OctoMap's registration pattern (ColorOcTree, OcTreeStamped): a static member whose
  // constructor registers the prototype when the library is loaded. The constructor of the
  // tree calls ensureLinking() so that the member is referenced and cannot be dropped.
  class StaticMemberInitializer {
   public:
    StaticMemberInitializer() { ErgoOcTree::ensure_registered(); }
    void ensureLinking() {}
  };
  static StaticMemberInitializer ergo_octree_member_init_;
};

}  // namespace csef::formats
