// read_ergo_octree: tree (a) back to a dense grid. The file is checked completely first
// (octomap_ot_file.cpp) and only then handed to OctoMap's factory, so OctoMap never prints,
// throws or recurses on bad bytes; the factory path also proves the type is registered.
#include <octomap/AbstractOcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <istream>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "csef/formats/hdf5_io.hpp"
#include "csef/formats/octomap_io.hpp"
#include "csef/formats/schema.hpp"
#include "octomap_ergo_tree.hpp"
#include "octomap_ot_file.hpp"
#include "octomap_text.hpp"
#include "octomap_voxels.hpp"

namespace csef::formats {
namespace {

struct KeyBox {
  std::array<int, 3> lo{};  // inclusive keys
  std::array<int, 3> hi{};
};

AxisInfo make_axis(const char* name, const char* long_name, int lo_key, int hi_key, double r) {
  AxisInfo a;
  a.name = name;
  a.units = "m";
  a.long_name = long_name;
  a.axis.min = (lo_key - detail::kOctreeKeyOffset + 0.5) * r;
  a.axis.max = (hi_key - detail::kOctreeKeyOffset + 0.5) * r;
  a.axis.count = hi_key - lo_key + 1;
  return a;
}

}  // namespace

Result<FieldFile> read_ergo_octree(const std::string& path, float penalty,
                                   std::uint64_t max_voxels) {
  try {
    if (!std::isfinite(penalty)) {
      return make_error(path + ": the penalty " + detail::octo_fmt(penalty) +
                        " is not finite (field files hold finite values only)");
    }
    auto file = detail::load_ot_file(path);
    if (!file) return make_error(file.error());
    if (file->header.id != kErgoOcTreeType) {
      return make_error(path + ": tree type is '" + file->header.id + "', expected '" +
                        kErgoOcTreeType + "' (only write_ergo_octree files carry F_e)");
    }
    auto scan = detail::scan_ot_nodes(*file);
    if (!scan) return make_error(scan.error());
    if (scan->leaves == 0) return make_error(path + ": the tree is empty (no leaves)");
    if (auto v = detail::verify_ot_checksum(*file); !v) return make_error(v.error());

    ensure_ergo_octree_registered();
    std::unique_ptr<octomap::AbstractOcTree> abstract(
        octomap::AbstractOcTree::createTree(file->header.id, file->header.resolution));
    auto* tree = dynamic_cast<ErgoOcTree*>(abstract.get());
    if (tree == nullptr) {
      return make_error(path + ": OctoMap's factory does not know '" + file->header.id +
                        "' (ensure_ergo_octree_registered failed)");
    }
    {
      detail::ByteViewBuf buf(file->bytes.data() + file->data_offset,
                              file->bytes.size() - file->data_offset);
      std::istream in(&buf);
      tree->readData(in);
      if (!in) return make_error(path + ": cannot read the node data");
    }
    file->bytes = std::string();  // the tree holds it now

    // Bounding box of all leaves, pruned ones counted with their full extent.
    KeyBox box;
    bool first = true;
    const int depth_max = static_cast<int>(tree->getTreeDepth());
    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
      const octomap::OcTreeKey k = it.getIndexKey();
      const int side = 1 << (depth_max - static_cast<int>(it.getDepth()));
      for (int a = 0; a < 3; ++a) {
        const int lo = k[static_cast<unsigned>(a)];
        const int hi = lo + side - 1;
        auto& blo = box.lo[static_cast<std::size_t>(a)];
        auto& bhi = box.hi[static_cast<std::size_t>(a)];
        blo = first ? lo : std::min(blo, lo);
        bhi = first ? hi : std::max(bhi, hi);
      }
      first = false;
    }
    // Field axes need two nodes: pad a one-voxel extent with an unknown neighbour.
    for (int a = 0; a < 3; ++a) {
      auto& lo = box.lo[static_cast<std::size_t>(a)];
      auto& hi = box.hi[static_cast<std::size_t>(a)];
      if (lo != hi) continue;
      if (hi < 65535) {
        ++hi;
      } else {
        --lo;
      }
    }
    std::array<std::uint64_t, 3> n{};
    std::uint64_t total = 1;
    for (std::size_t a = 0; a < 3; ++a) {
      n[a] = static_cast<std::uint64_t>(box.hi[a] - box.lo[a] + 1);
      total *= n[a];  // at most 2^48: no overflow
    }
    if (total > max_voxels) {
      return make_error(path + ": the leaves span " + std::to_string(n[0]) + " x " +
                        std::to_string(n[1]) + " x " + std::to_string(n[2]) + " = " +
                        std::to_string(total) + " voxels, more than the limit of " +
                        std::to_string(max_voxels));
    }

    const double r = tree->getResolution();
    FieldFile out;
    out.kind = "tsef";
    out.axes.push_back(make_axis("x", "x in the shoulder frame", box.lo[0], box.hi[0], r));
    out.axes.push_back(make_axis("y", "y in the shoulder frame", box.lo[1], box.hi[1], r));
    out.axes.push_back(make_axis("z", "z in the shoulder frame", box.lo[2], box.hi[2], r));
    out.value.name = schema::kValueLayer;
    out.value.units = "rad";
    out.value.long_name = "task-space ergonomic field F_e";
    out.value.data.assign(static_cast<std::size_t>(total), penalty);
    Layer reach;
    reach.name = kReachableLayer;
    reach.units = "1";
    reach.long_name = "reachable (1) or not (0)";
    reach.data.assign(static_cast<std::size_t>(total), 0.0f);

    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
      if (!tree->isNodeOccupied(*it)) continue;  // free leaves: unreachable, as unknown space
      const float v = it->ergo();
      const octomap::OcTreeKey k = it.getIndexKey();
      const int side = 1 << (depth_max - static_cast<int>(it.getDepth()));
      for (int x = k[0]; x < k[0] + side; ++x) {
        for (int y = k[1]; y < k[1] + side; ++y) {
          const std::size_t row = (static_cast<std::size_t>(x - box.lo[0]) * n[1] +
                                   static_cast<std::size_t>(y - box.lo[1])) *
                                      n[2] +
                                  static_cast<std::size_t>(k[2] - box.lo[2]);
          for (int z = 0; z < side; ++z) {
            out.value.data[row + static_cast<std::size_t>(z)] = v;
            reach.data[row + static_cast<std::size_t>(z)] = 1.0f;
          }
        }
      }
    }
    out.extra_layers.push_back(std::move(reach));
    if (auto v = validate_field(out); !v) return make_error(path + ": " + v.error());
    return out;
  } catch (const std::bad_alloc&) {
    return make_error(path + ": out of memory while reading");
  } catch (const std::exception& e) {
    return make_error(path + ": " + e.what());
  } catch (...) {
    return make_error(path + ": unexpected error while reading");
  }
}

Result<runtime::AnyGrid> read_ergo_octree_grid(const std::string& path, float penalty,
                                               std::uint64_t max_voxels) {
  auto field = read_ergo_octree(path, penalty, max_voxels);
  if (!field) return make_error(field.error());
  auto grid = to_runtime_grid(*field);
  if (!grid) return make_error(path + ": " + grid.error());
  return grid;
}

}  // namespace csef::formats
