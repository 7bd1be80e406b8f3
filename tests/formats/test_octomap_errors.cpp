// Every fault the OctoMap writers and readers diagnose: one line "<path>: <what>", never a
// throw, a crash or OctoMap's own console output.
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "csef/formats/octomap_io.hpp"
#include "test_octomap_support.hpp"
#include "test_support.hpp"

using namespace csef::formats;
using csef::formats::test::TempDir;
using csef::formats::test::TsefGrid;

namespace {

template <class T>
void require_error(const csef::Result<T>& r, const std::string& path, const std::string& fragment) {
  REQUIRE_FALSE(r.ok());
  INFO("error: " << r.error());
  CHECK(r.error().rfind(path + ": ", 0) == 0);
  CHECK(r.error().find(fragment) != std::string::npos);
  CHECK(r.error().find('\n') == std::string::npos);
}

// Captures std::cerr (where OctoMap's *_STR macros print) for the scope.
class CerrCapture {
 public:
  CerrCapture() : old_(std::cerr.rdbuf(buf_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(old_); }
  std::string text() const { return buf_.str(); }

 private:
  std::ostringstream buf_;
  std::streambuf* old_;
};

// Reading must fail with `fragment` through every entry point, silently.
void require_read_error(const std::string& path, const std::string& fragment) {
  CerrCapture cerr;
  require_error(read_ergo_octree(path, test::kPenalty), path, fragment);
  require_error(read_ergo_octree_grid(path, test::kPenalty), path, fragment);
  CHECK(cerr.text().empty());
}

// A write must fail with `fragment` for both trees and leave the directory empty.
void require_write_error(const FieldFile& f, const std::string& fragment,
                         const OctreeOptions& opt = {}) {
  TempDir dir;
  const std::string path = dir.file("out.ot");
  require_error(write_ergo_octree(path, f, opt), path, fragment);
  require_error(write_color_octree(path, f, opt), path, fragment);
  CHECK(dir.entries().empty());
}

std::string good_ergo_file(const TempDir& dir, const std::string& name = "good.ot") {
  const std::string path = dir.file(name);
  REQUIRE(write_ergo_octree(path, test::sample_tsef()).ok());
  return path;
}

// Offset of the node data (just after the "data" line).
std::size_t data_offset(const std::string& bytes) {
  const std::size_t p = bytes.find("\ndata\n");
  REQUIRE(p != std::string::npos);
  return p + 6;
}

}  // namespace

// ---- writing -------------------------------------------------------------------------

TEST_CASE("write octree: the field must be a 3-D tsef with a reachable layer",
          "[formats][octomap][errors]") {
  FieldFile f = test::sample_tsef();
  SECTION("not 3-D") {
    f.axes.pop_back();
    const std::size_t n = static_cast<std::size_t>(f.axes[0].axis.count * f.axes[1].axis.count);
    f.value.data.resize(n);
    f.extra_layers[0].data.resize(n);
    require_write_error(f, "field has 2 axes; an OctoMap tree needs 3");
  }
  SECTION("not a tsef") {
    f.kind = "csef";
    require_write_error(f, "kind is 'csef', expected 'tsef'");
  }
  SECTION("no reachable layer") {
    f.extra_layers.clear();
    require_write_error(f, "extra layer 'reachable' is missing");
  }
  SECTION("reachable with 2 components") {
    f.extra_layers[0].components = 2;
    f.extra_layers[0].data.resize(f.extra_layers[0].data.size() * 2, 0.0f);
    require_write_error(f, "layer 'reachable' has 2 components, expected 1");
  }
  SECTION("reachable not 0 or 1") {
    f.extra_layers[0].data[5] = 0.5f;
    require_write_error(f, "layer 'reachable' has the value 0.5 at node 5; expected 0 or 1");
  }
  SECTION("nothing reachable") {
    for (float& m : f.extra_layers[0].data) m = 0.0f;
    require_write_error(f, "no node is reachable");
  }
  SECTION("invalid field (validate_field)") {
    f.value.data.pop_back();
    require_write_error(f, "layer 'value' has");
  }
  SECTION("invalid quantum") {
    OctreeOptions opt;
    opt.quantum = -1e-3;
    require_write_error(f, "quantum -0.001 is invalid", opt);
    opt.quantum = std::numeric_limits<double>::quiet_NaN();
    require_write_error(f, "is invalid", opt);
  }
}

TEST_CASE("write octree: the axes must be aligned to OctoMap voxels",
          "[formats][octomap][errors]") {
  auto all = [](double, double, double) { return true; };
  auto one = [](double, double, double) { return 1.0f; };
  const TsefGrid g{0.01, {-4, -4, -4}, {8, 8, 8}};
  FieldFile f = test::make_tsef(g, all, one);

  SECTION("spacings differ") {
    f.axes[1].axis.max = f.axes[1].axis.min + 7 * 0.011;
    require_write_error(f, "axis 'y': spacing 0.01");
  }
  SECTION("nodes between voxel centres") {
    f.axes[2].axis.min += 0.003;
    f.axes[2].axis.max += 0.003;
    require_write_error(f, "axis 'z': node 0 at -0.03");
    require_write_error(f, "is not an OctoMap voxel centre (k + 0.5) * 0.01");
  }
  SECTION("nodes on voxel faces (integer multiples of r)") {
    f.axes[0].axis.min = -0.04;
    f.axes[0].axis.max = 0.03;
    require_write_error(f, "axis 'x': node 0 at -0.04 is not an OctoMap voxel centre");
  }
  SECTION("spacing within tolerance but drifting over many nodes") {
    const TsefGrid big{0.01, {0, 0, 0}, {2, 2, 5000}};
    FieldFile b = test::make_tsef(big, all, one);
    b.axes[2].axis.max = b.axes[2].axis.min + 4999 * 0.01 * (1 + 0.9e-6);
    require_write_error(b, "axis 'z': node 4999");
  }
  SECTION("within the tolerance passes") {
    f.axes[0].axis.min += 0.5e-8;
    f.axes[0].axis.max += 0.5e-8;
    TempDir dir;
    CHECK(write_ergo_octree(dir.file("ok.ot"), f).ok());
  }
}

TEST_CASE("write octree: keys must fit 16 bits", "[formats][octomap][errors]") {
  auto all = [](double, double, double) { return true; };
  auto one = [](double, double, double) { return 1.0f; };
  SECTION("below") {
    const TsefGrid g{0.01, {-32769, 0, 0}, {2, 2, 2}};
    require_write_error(test::make_tsef(g, all, one), "axis 'x': nodes from -327.68");
    require_write_error(test::make_tsef(g, all, one), "16-bit key range");
  }
  SECTION("above") {
    const TsefGrid g{0.01, {0, 0, 32767}, {2, 2, 2}};
    require_write_error(test::make_tsef(g, all, one), "axis 'z': nodes from");
  }
  SECTION("far away at a fine resolution") {
    const TsefGrid g{0.001, {0, 40000, 0}, {2, 2, 2}};
    require_write_error(test::make_tsef(g, all, one), "axis 'y'");
  }
}

TEST_CASE("write octree: target directory and atomicity", "[formats][octomap][errors]") {
  TempDir dir;
  const FieldFile f = test::sample_tsef();
  SECTION("missing directory") {
    const std::string path = dir.file("no/such/t.ot");
    require_error(write_ergo_octree(path, f), path, "does not exist");
    require_error(write_color_octree(path, f), path, "does not exist");
  }
  SECTION("a directory") {
    const std::string path = dir.path().string();
    require_error(write_ergo_octree(path, f), path, "is a directory");
  }
  SECTION("a failed write leaves the old file") {
    const std::string path = good_ergo_file(dir, "t.ot");
    const std::string before = test::read_bytes(path);
    FieldFile bad = f;
    bad.kind = "csef";
    REQUIRE_FALSE(write_ergo_octree(path, bad).ok());
    CHECK(test::read_bytes(path) == before);
    CHECK(dir.entries() == std::vector<std::string>{"t.ot"});
  }
}

// ---- reading -------------------------------------------------------------------------

TEST_CASE("read_ergo_octree: missing, directory, not an .ot file", "[formats][octomap][errors]") {
  TempDir dir;
  SECTION("missing") { require_read_error(dir.file("nope.ot"), "no such file"); }
  SECTION("a directory") { require_read_error(dir.path().string(), "is a directory"); }
  SECTION("text") {
    test::write_text_file(dir.file("t.ot"), "x,y,z,value\n0,0,0,1\n");
    require_read_error(dir.file("t.ot"), "not an OctoMap .ot file");
  }
  SECTION("empty") {
    test::write_text_file(dir.file("e.ot"), "");
    require_read_error(dir.file("e.ot"), "not an OctoMap .ot file");
  }
  SECTION("an HDF5 field file's first bytes") {
    test::write_bytes(dir.file("h.ot"), std::string("\x89HDF\r\n\x1a\n\0\0\0", 11));
    require_read_error(dir.file("h.ot"), "not an OctoMap .ot file");
  }
  SECTION("an occupancy-only .bt file") {
    octomap::OcTree t(0.05);
    t.updateNode(octomap::point3d(0.1f, 0.1f, 0.1f), true);
    REQUIRE(t.writeBinary(dir.file("b.bt")));
    require_read_error(dir.file("b.bt"), "binary tree (.bt");
  }
}

TEST_CASE("read_ergo_octree: wrong tree type", "[formats][octomap][errors]") {
  TempDir dir;
  SECTION("an OcTree") {
    octomap::OcTree t(0.05);
    t.updateNode(octomap::point3d(0.1f, 0.1f, 0.1f), true);
    REQUIRE(t.write(dir.file("o.ot")));
    require_read_error(dir.file("o.ot"), "tree type is 'OcTree', expected 'csef::ErgoOcTree'");
    // octree_stats knows it.
    auto s = octree_stats(dir.file("o.ot"));
    REQUIRE(s.ok());
    CHECK(s->tree_type == "OcTree");
    CHECK(s->voxels == 1);
    CHECK_FALSE(s->has_value_range);
  }
  SECTION("a ColorOcTree of csef") {
    REQUIRE(write_color_octree(dir.file("c.ot"), test::sample_tsef()).ok());
    require_read_error(dir.file("c.ot"), "tree type is 'ColorOcTree', expected");
  }
  SECTION("a type octree_stats does not know") {
    std::string bytes = test::read_bytes(good_ergo_file(dir));
    const std::size_t p = bytes.find("id csef::ErgoOcTree");
    bytes.replace(p, std::strlen("id csef::ErgoOcTree"), "id OcTreeStamped");
    test::write_bytes(dir.file("s.ot"), bytes);
    require_read_error(dir.file("s.ot"), "tree type is 'OcTreeStamped'");
    require_error(octree_stats(dir.file("s.ot")), dir.file("s.ot"), "is not supported");
  }
}

TEST_CASE("read_ergo_octree: truncated and damaged files", "[formats][octomap][errors]") {
  TempDir dir;
  const std::string good = test::read_bytes(good_ergo_file(dir));
  const std::size_t off = data_offset(good);
  const std::string path = dir.file("bad.ot");

  SECTION("cut inside the header") {
    test::write_bytes(path, good.substr(0, off - 3));
    require_read_error(path, "truncated or damaged header (no 'data' line)");
  }
  SECTION("cut anywhere in the node data") {
    // Every cut, in steps that hit all byte positions inside a node (8 + 1 bytes).
    const std::size_t n = good.size() - off;
    for (std::size_t cut = 0; cut < n; cut += (cut < 200 || n - cut < 200) ? 1 : 97) {
      test::write_bytes(path, good.substr(0, off + cut));
      auto r = read_ergo_octree(path, test::kPenalty);
      REQUIRE_FALSE(r.ok());
      REQUIRE(r.error().find(path + ": truncated file") == 0);
      REQUIRE(r.error().find('\n') == std::string::npos);
    }
    require_error(octree_stats(path), path, "truncated file");
  }
  SECTION("trailing bytes") {
    test::write_bytes(path, good + "junk");
    require_read_error(path, "4 unexpected bytes after the last node");
  }
  SECTION("node count differs from the header") {
    std::string bytes = good;
    const std::size_t p = bytes.find("\nsize ") + 6;
    bytes.insert(p, "1");  // size N -> 1N
    test::write_bytes(path, bytes);
    require_read_error(path, "the header declares");
  }
  SECTION("a non-finite F_e") {
    std::string bytes = good;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&bytes[off + 4], &nan, sizeof nan);  // root's F_e
    test::write_bytes(path, bytes);
    require_read_error(path, "node 1 holds a non-finite value");
  }
  SECTION("children below depth 16") {
    // 18 nodes in a chain, each with child 0 only: the 17th would sit below the leaves.
    std::string bytes = good.substr(0, off);
    const std::size_t p = bytes.find("\nsize ") + 6;
    bytes.replace(p, bytes.find('\n', p) - p, "18");
    const float node[2] = {1.0f, 0.5f};
    for (int i = 0; i < 18; ++i) {
      bytes.append(reinterpret_cast<const char*>(node), sizeof node);
      bytes.push_back(i < 17 ? '\x01' : '\x00');
    }
    test::write_bytes(path, bytes);
    require_read_error(path, "children below the finest level");
  }
  SECTION("invalid resolution") {
    std::string bytes = good;
    const std::size_t p = bytes.find("\nres ") + 5;
    bytes.replace(p, bytes.find('\n', p) - p, "-0.5");
    test::write_bytes(path, bytes);
    require_read_error(path, "invalid resolution '-0.5'");
  }
  SECTION("no id") {
    std::string bytes = good;
    bytes.replace(bytes.find("\nid "), 3, "\nxx");
    test::write_bytes(path, bytes);
    require_read_error(path, "no tree type");
  }
  SECTION("an empty tree") {
    std::string bytes = good.substr(0, off);
    const std::size_t p = bytes.find("\nsize ") + 6;
    bytes.replace(p, bytes.find('\n', p) - p, "0");
    test::write_bytes(path, bytes);
    require_read_error(path, "the tree is empty");
  }
}

TEST_CASE("read_ergo_octree: penalty and voxel limit", "[formats][octomap][errors]") {
  TempDir dir;
  const std::string path = good_ergo_file(dir);
  require_error(read_ergo_octree(path, std::numeric_limits<float>::infinity()), path,
                "the penalty inf is not finite");
  require_error(read_ergo_octree(path, test::kPenalty, 1000), path,
                "20 x 20 x 20 = 8000 voxels, more than the limit of 1000");
  CHECK(read_ergo_octree(path, test::kPenalty, 8000).ok());
}
