// Tree (a) (csef::ErgoOcTree) and tree (b) (ColorOcTree): written from synthetic TSEF fields
// and checked with OctoMap's own reader (AbstractOcTree::read), then read back into fields.
#include <octomap/AbstractOcTree.h>
#include <octomap/ColorOcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "csef/formats/octomap_io.hpp"
#include "octomap_ergo_tree.hpp"
#include "test_octomap_support.hpp"
#include "test_support.hpp"

using namespace csef::formats;
using csef::formats::test::TempDir;
using csef::formats::test::TsefGrid;
namespace fs = std::filesystem;

namespace {

octomap::OcTreeKey key_of(const TsefGrid& g, int i, int j, int k) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(g.k0[0] + i + 32768),
                            static_cast<octomap::key_type>(g.k0[1] + j + 32768),
                            static_cast<octomap::key_type>(g.k0[2] + k + 32768));
}

std::unique_ptr<octomap::AbstractOcTree> octomap_read(const std::string& path) {
  return std::unique_ptr<octomap::AbstractOcTree>(octomap::AbstractOcTree::read(path));
}

// Voxel index k of a node coordinate of a field read back (centres at (k + 0.5) r).
int voxel_index(double c, double r) { return static_cast<int>(std::lround(c / r - 0.5)); }

}  // namespace

TEST_CASE("ErgoOcTree: AbstractOcTree::read returns the registered type", "[formats][octomap]") {
  TempDir dir;
  const TsefGrid g;
  const FieldFile f = test::sample_tsef(g);
  const std::string path = dir.file("tsef.ot");
  REQUIRE(write_ergo_octree(path, f).ok());

  // No ensure_ergo_octree_registered() here: the static initializer of csef_formats must
  // have registered the type when the library was loaded (CTest runs this case alone in
  // its own process, so no earlier read_ergo_octree call can have done it).
  auto tree = octomap_read(path);
  REQUIRE(tree != nullptr);
  CHECK(tree->getTreeType() == kErgoOcTreeType);
  CHECK(tree->getTreeType() == "csef::ErgoOcTree");
  auto* ergo = dynamic_cast<ErgoOcTree*>(tree.get());
  REQUIRE(ergo != nullptr);
  CHECK(ergo->getResolution() == g.r);

  // Every node: occupied leaf with the quantised F_e where reachable, unknown elsewhere.
  const auto& reach = f.find_layer(kReachableLayer)->data;
  int checked = 0;
  for (int i = 0; i < g.n[0]; ++i) {
    for (int j = 0; j < g.n[1]; ++j) {
      for (int k = 0; k < g.n[2]; ++k) {
        const std::size_t idx = g.index(i, j, k);
        const ErgoOcTreeNode* node = ergo->search(key_of(g, i, j, k));
        if (reach[idx] == 1.0f) {
          REQUIRE(node != nullptr);
          CHECK(ergo->isNodeOccupied(node));
          CHECK(node->ergo() == quantize_ergo_value(f.value.data[idx], kDefaultErgoQuantum));
          ++checked;
        } else {
          CHECK(node == nullptr);
        }
      }
    }
  }
  CHECK(checked > 1000);

  // Registering again is harmless (no second prototype, the factory still works).
  ensure_ergo_octree_registered();
  ensure_ergo_octree_registered();
  auto again = octomap_read(path);
  CHECK(dynamic_cast<ErgoOcTree*>(again.get()) != nullptr);
}

TEST_CASE("ErgoOcTree: round trip reproduces values within the quantum and the mask exactly",
          "[formats][octomap]") {
  TempDir dir;
  const TsefGrid g;
  const FieldFile f = test::sample_tsef(g);
  const auto& reach = f.find_layer(kReachableLayer)->data;
  const std::string path = dir.file("tsef.ot");
  OctreeOptions opt;
  SECTION("default quantum") {}
  SECTION("coarse quantum") { opt.quantum = 0.05; }
  SECTION("no quantisation") { opt.quantum = 0.0; }
  REQUIRE(write_ergo_octree(path, f, opt).ok());

  const float penalty = 42.0f;
  auto back = read_ergo_octree(path, penalty);
  REQUIRE(back.ok());
  REQUIRE(back->kind == "tsef");
  REQUIRE(back->axes.size() == 3);
  const Layer* back_reach = back->find_layer(kReachableLayer);
  REQUIRE(back_reach != nullptr);

  // The box is the bounding box of the reachable nodes: sphere (k = -10..9) and block (0..7).
  for (int a = 0; a < 3; ++a) {
    const auto& ax = back->axes[static_cast<std::size_t>(a)];
    CHECK(ax.units == "m");
    CHECK(voxel_index(ax.axis.min, g.r) == -10);
    CHECK(voxel_index(ax.axis.max, g.r) == 9);
    CHECK(ax.axis.count == 20);
    CHECK(std::fabs(ax.axis.spacing() - g.r) < 1e-12);
  }
  CHECK(back->axes[0].name == "x");
  CHECK(back->axes[2].name == "z");

  std::size_t idx = 0;
  std::size_t reachable = 0;
  for (int i = 0; i < back->axes[0].axis.count; ++i) {
    for (int j = 0; j < back->axes[1].axis.count; ++j) {
      for (int k = 0; k < back->axes[2].axis.count; ++k, ++idx) {
        const int oi = voxel_index(back->axes[0].axis.node(i), g.r) - g.k0[0];
        const int oj = voxel_index(back->axes[1].axis.node(j), g.r) - g.k0[1];
        const int ok = voxel_index(back->axes[2].axis.node(k), g.r) - g.k0[2];
        const std::size_t o = g.index(oi, oj, ok);
        REQUIRE(back_reach->data[idx] == reach[o]);
        const float v = back->value.data[idx];
        if (reach[o] == 1.0f) {
          ++reachable;
          CHECK(v == quantize_ergo_value(f.value.data[o], opt.quantum));
          CHECK(std::fabs(v - f.value.data[o]) <= opt.quantum / 2 + 1e-6);
        } else {
          CHECK(v == penalty);
        }
      }
    }
  }
  CHECK(reachable == static_cast<std::size_t>(
                         std::count(reach.begin(), reach.end(), 1.0f)));  // none outside the box
}

TEST_CASE("ErgoOcTree: already quantised values round-trip exactly", "[formats][octomap]") {
  TempDir dir;
  const TsefGrid g{0.01, {-5, 3, -20}, {11, 6, 9}};
  const FieldFile f = test::make_tsef(
      g, [](double x, double, double) { return x < 0.02; },
      [](double x, double y, double z) {
        return quantize_ergo_value(static_cast<float>(1.0 + x + 2 * y - z), 1e-3);
      });
  const std::string path = dir.file("q.ot");
  REQUIRE(write_ergo_octree(path, f).ok());
  auto back = read_ergo_octree(path, test::kPenalty);
  REQUIRE(back.ok());
  // Reachable: x < 0.02 m, i.e. k = -5..1 on x; the full y and z extents.
  REQUIRE(back->axes[0].axis.count == 7);
  REQUIRE(back->axes[1].axis.count == 6);
  REQUIRE(back->axes[2].axis.count == 9);
  for (std::size_t i = 0; i < back->value.data.size(); ++i) {
    REQUIRE(back->value.data[i] == f.value.data[i]);  // x is the slowest axis: same prefix
  }
}

TEST_CASE("ErgoOcTree: pruning collapses the constant region", "[formats][octomap]") {
  TempDir dir;
  const TsefGrid g;
  const std::string path = dir.file("p.ot");

  SECTION("a constant octant becomes one leaf and reads back as all its voxels") {
    const FieldFile f = test::make_tsef(
        g, [g](double x, double y, double z) { return test::in_block(g, x, y, z); },
        [](double, double, double) { return test::kBlockValue; });
    OctreeStats s;
    REQUIRE(write_ergo_octree(path, f, {}, &s).ok());
    CHECK(s.voxels == 512);
    CHECK(s.leaves == 1);
    CHECK(s.tree_type == kErgoOcTreeType);
    auto back = read_ergo_octree(path, test::kPenalty);
    REQUIRE(back.ok());
    REQUIRE(back->value.data.size() == 512);
    for (float v : back->value.data) CHECK(v == test::kBlockValue);
    for (float m : back->find_layer(kReachableLayer)->data) CHECK(m == 1.0f);

    auto tree = octomap_read(path);
    auto* ergo = dynamic_cast<ErgoOcTree*>(tree.get());
    REQUIRE(ergo != nullptr);
    CHECK(ergo->getNumLeafNodes() == 1);
    auto it = ergo->begin_leafs();
    REQUIRE(it != ergo->end_leafs());
    CHECK(it.getDepth() == 13);  // 2^3 voxels per side
    CHECK(it->ergo() == test::kBlockValue);
  }

  SECTION("the sample field prunes; unpruned, every voxel is a leaf") {
    const FieldFile f = test::sample_tsef(g);
    const auto& reach = f.find_layer(kReachableLayer)->data;
    const auto reachable = static_cast<std::uint64_t>(std::count(reach.begin(), reach.end(), 1.0f));
    OctreeStats pruned, unpruned;
    REQUIRE(write_ergo_octree(path, f, {}, &pruned).ok());
    OctreeOptions no_prune;
    no_prune.prune = false;
    REQUIRE(write_ergo_octree(dir.file("u.ot"), f, no_prune, &unpruned).ok());
    CHECK(pruned.voxels == reachable);
    CHECK(unpruned.voxels == reachable);
    CHECK(unpruned.leaves == reachable);
    // The block (512 voxels) collapses to one leaf at least.
    CHECK(pruned.leaves <= reachable - 511);
    CHECK(pruned.nodes < unpruned.nodes);
    CHECK(pruned.file_bytes < unpruned.file_bytes);
    CHECK(pruned.file_bytes == fs::file_size(path));
    // Both read back identically.
    auto a = read_ergo_octree(path, test::kPenalty);
    auto b = read_ergo_octree(dir.file("u.ot"), test::kPenalty);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(a->value.data == b->value.data);
  }

  SECTION("unquantised smooth values do not prune, quantised ones do") {
    // F_e varying by 1e-5 rad per voxel inside the block: one value per 1e-3 quantum.
    const FieldFile f = test::make_tsef(
        g, [g](double x, double y, double z) { return test::in_block(g, x, y, z); },
        [](double x, double, double) { return static_cast<float>(0.5 + 1e-4 * x); });
    OctreeStats exact, quantised;
    OctreeOptions raw;
    raw.quantum = 0.0;
    REQUIRE(write_ergo_octree(path, f, raw, &exact).ok());
    REQUIRE(write_ergo_octree(path, f, {}, &quantised).ok());
    CHECK(exact.leaves > 1);
    CHECK(quantised.leaves == 1);
  }
}

TEST_CASE("ColorOcTree: stock type, documented colours, occupancy only where reachable",
          "[formats][octomap]") {
  TempDir dir;
  const TsefGrid g;
  const FieldFile f = test::sample_tsef(g);
  const auto& reach = f.find_layer(kReachableLayer)->data;
  const std::string path = dir.file("color.ot");
  OctreeStats s;
  REQUIRE(write_color_octree(path, f, {}, &s).ok());
  CHECK(s.tree_type == "ColorOcTree");
  REQUIRE(s.has_value_range);

  // The range is that of the quantised reachable values.
  float lo = 1e9f, hi = -1e9f;
  std::size_t lo_idx = 0, hi_idx = 0;
  for (std::size_t i = 0; i < reach.size(); ++i) {
    if (reach[i] != 1.0f) continue;
    const float v = quantize_ergo_value(f.value.data[i], kDefaultErgoQuantum);
    if (v < lo) lo = v, lo_idx = i;
    if (v > hi) hi = v, hi_idx = i;
  }
  CHECK(s.value_min == lo);
  CHECK(s.value_max == hi);

  auto tree = octomap_read(path);
  REQUIRE(tree != nullptr);
  CHECK(tree->getTreeType() == "ColorOcTree");
  auto* color = dynamic_cast<octomap::ColorOcTree*>(tree.get());
  REQUIRE(color != nullptr);

  using Color = octomap::ColorOcTreeNode::Color;
  int occupied = 0;
  for (int i = 0; i < g.n[0]; ++i) {
    for (int j = 0; j < g.n[1]; ++j) {
      for (int k = 0; k < g.n[2]; ++k) {
        const std::size_t idx = g.index(i, j, k);
        const octomap::ColorOcTreeNode* node = color->search(key_of(g, i, j, k));
        if (reach[idx] != 1.0f) {
          CHECK(node == nullptr);
          continue;
        }
        REQUIRE(node != nullptr);
        CHECK(color->isNodeOccupied(node));
        ++occupied;
        const auto rgb =
            ergo_color(quantize_ergo_value(f.value.data[idx], kDefaultErgoQuantum), lo, hi);
        CHECK(node->getColor() == Color(rgb[0], rgb[1], rgb[2]));
        if (idx == lo_idx) CHECK(node->getColor() == Color(68, 1, 84));     // viridis(0)
        if (idx == hi_idx) CHECK(node->getColor() == Color(253, 231, 37));  // viridis(1)
      }
    }
  }
  CHECK(occupied == std::count(reach.begin(), reach.end(), 1.0f));
  // The constant block is one colour and prunes; the smooth part keeps its colours.
  CHECK(s.leaves < s.voxels);
  CHECK(color->getNumLeafNodes() == s.leaves);

  auto st = octree_stats(path);
  REQUIRE(st.ok());
  CHECK(st->tree_type == "ColorOcTree");
  CHECK(st->leaves == s.leaves);
  CHECK(st->voxels == s.voxels);
  CHECK(st->nodes == s.nodes);
  CHECK(st->file_bytes == fs::file_size(path));
  CHECK(st->has_value_range);
  CHECK(st->value_min == lo);
  CHECK(st->value_max == hi);
}

TEST_CASE("ergo_color: the documented viridis anchors", "[formats][octomap]") {
  using Rgb = std::array<std::uint8_t, 3>;
  CHECK(ergo_color(0.0, 0.0, 1.0) == Rgb{68, 1, 84});
  CHECK(ergo_color(0.5, 0.0, 1.0) == Rgb{33, 145, 140});
  CHECK(ergo_color(1.0, 0.0, 1.0) == Rgb{253, 231, 37});
  CHECK(ergo_color(2.0, 1.0, 3.0) == Rgb{33, 145, 140});
  CHECK(ergo_color(0.05, 0.0, 1.0) == Rgb{70, 19, 101});   // halfway 0 -> 0.1, rounded
  CHECK(ergo_color(0.95, 0.0, 1.0) == Rgb{221, 227, 38});  // halfway 0.9 -> 1 (37.5 -> 38)
  CHECK(ergo_color(-5.0, 0.0, 1.0) == Rgb{68, 1, 84});     // clamped
  CHECK(ergo_color(5.0, 0.0, 1.0) == Rgb{253, 231, 37});
  CHECK(ergo_color(0.7, 0.7, 0.7) == Rgb{68, 1, 84});  // empty range: t = 0
}

TEST_CASE("quantize_ergo_value: nearest multiple, idempotent", "[formats][octomap]") {
  CHECK(quantize_ergo_value(0.12345f, 1e-3) == 0.123f);
  CHECK(quantize_ergo_value(0.1236f, 1e-3) == 0.124f);
  CHECK(quantize_ergo_value(-0.0104f, 1e-3) == -0.01f);
  CHECK(quantize_ergo_value(0.12345f, 0.0) == 0.12345f);
  for (float v = -3.0f; v < 3.0f; v += 0.0137f) {
    const float q = quantize_ergo_value(v, 1e-3);
    CHECK(quantize_ergo_value(q, 1e-3) == q);
    CHECK(std::fabs(q - v) <= 0.5e-3 + 1e-6);
  }
}

TEST_CASE("octree_stats and write stats of tree (a)", "[formats][octomap]") {
  TempDir dir;
  const FieldFile f = test::sample_tsef();
  const std::string path = dir.file("a.ot");
  OctreeStats w;
  REQUIRE(write_ergo_octree(path, f, {}, &w).ok());
  auto s = octree_stats(path);
  REQUIRE(s.ok());
  CHECK(s->tree_type == kErgoOcTreeType);
  CHECK(s->resolution == 0.02);
  CHECK(s->voxels == w.voxels);
  CHECK(s->leaves == w.leaves);
  CHECK(s->nodes == w.nodes);
  CHECK(s->file_bytes == w.file_bytes);
  CHECK(s->has_value_range);
  CHECK(s->value_min == w.value_min);
  CHECK(s->value_max == w.value_max);
  CHECK(w.value_min < 0.0f);  // the smooth part dips below zero near y = -0.2 m
  CHECK(w.value_max >= test::kBlockValue);
}

TEST_CASE("ErgoOcTree: resolution and key range extremes survive the file", "[formats][octomap]") {
  TempDir dir;
  const std::string path = dir.file("r.ot");
  auto all = [](double, double, double) { return true; };
  auto one = [](double, double, double) { return 1.0f; };

  SECTION("a resolution with many digits") {
    // OctoMap's own writer prints "res" with 6 digits; 0.0123456789 would become 0.0123457.
    const TsefGrid g{0.0123456789, {-3, 0, 5}, {4, 3, 2}};
    const FieldFile f = test::make_tsef(g, all, one);
    REQUIRE(write_ergo_octree(path, f).ok());
    auto tree = octomap_read(path);
    REQUIRE(tree != nullptr);
    // r is the x spacing, bit for bit (17 digits in the header).
    CHECK(tree->getResolution() == f.axes[0].axis.spacing());
    CHECK(tree->getResolution() == Approx(0.0123456789).epsilon(1e-12));
    auto back = read_ergo_octree(path, test::kPenalty);
    REQUIRE(back.ok());
    CHECK(back->axes[0].axis.min == Approx(-2.5 * 0.0123456789).epsilon(1e-14));
    CHECK(back->axes[2].axis.max == Approx(6.5 * 0.0123456789).epsilon(1e-14));
  }

  SECTION("the lowest and highest keys") {
    const TsefGrid g{0.01, {-32768, 32766, -1}, {2, 2, 2}};
    REQUIRE(write_ergo_octree(path, test::make_tsef(g, all, one)).ok());
    auto back = read_ergo_octree(path, test::kPenalty);
    REQUIRE(back.ok());
    CHECK(back->axes[0].axis.min == Approx(-32767.5 * 0.01));
    CHECK(back->axes[1].axis.max == Approx(32767.5 * 0.01));
    for (float m : back->find_layer(kReachableLayer)->data) CHECK(m == 1.0f);
  }

  SECTION("a single reachable voxel pads its axes to two nodes") {
    const TsefGrid g{0.05, {0, 0, 0}, {3, 3, 3}};
    const FieldFile f = test::make_tsef(
        g, [](double x, double y, double z) { return x < 0.05 && y < 0.05 && z < 0.05; }, one);
    REQUIRE(write_ergo_octree(path, f).ok());
    auto back = read_ergo_octree(path, -1.0f);
    REQUIRE(back.ok());
    for (const auto& ax : back->axes) CHECK(ax.axis.count == 2);
    const auto& m = back->find_layer(kReachableLayer)->data;
    CHECK(std::count(m.begin(), m.end(), 1.0f) == 1);
    CHECK(m[0] == 1.0f);
    CHECK(back->value.data[0] == 1.0f);
    CHECK(back->value.data[7] == -1.0f);
  }
}

TEST_CASE("read_ergo_octree_grid: a runtime grid of the tree", "[formats][octomap]") {
  TempDir dir;
  const TsefGrid g;
  const FieldFile f = test::sample_tsef(g);
  const std::string path = dir.file("g.ot");
  REQUIRE(write_ergo_octree(path, f).ok());
  auto grid = read_ergo_octree_grid(path, test::kPenalty);
  REQUIRE(grid.ok());
  REQUIRE(grid->dim() == 3);
  // At a voxel centre the interpolant is the node value.
  const double q[3] = {g.centre(0, 12), g.centre(1, 13), g.centre(2, 12)};
  double v = 0.0;
  (void)grid->sample(q, &v, nullptr);
  CHECK(v == Approx(quantize_ergo_value(f.value.data[g.index(12, 13, 12)], 1e-3)));
}

TEST_CASE("write: replaces an existing file and leaves no temporary", "[formats][octomap]") {
  TempDir dir;
  const std::string path = dir.file("t.ot");
  test::write_text_file(path, "old");
  REQUIRE(write_ergo_octree(path, test::sample_tsef()).ok());
  REQUIRE(write_color_octree(dir.file("c.ot"), test::sample_tsef()).ok());
  CHECK(dir.entries() == std::vector<std::string>{"c.ot", "t.ot"});
  CHECK(read_ergo_octree(path, test::kPenalty).ok());
}
