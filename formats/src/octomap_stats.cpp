// octree_stats: what `csef inspect` prints for an .ot file, from the header and the node
// structure alone (no tree is built, so it also works for types OctoMap would need to have
// registered).
#include <charconv>
#include <exception>
#include <new>
#include <string>
#include <system_error>

#include "csef/formats/octomap_io.hpp"
#include "octomap_ot_file.hpp"

namespace csef::formats {
namespace {

// "csef: colour = viridis(F_e) over [lo, hi] rad ..." as written by write_color_octree.
bool parse_color_range(const std::string& comment, float& lo, float& hi) {
  static const std::string kPrefix = "csef: colour = viridis(F_e) over [";
  if (comment.rfind(kPrefix, 0) != 0) return false;
  const char* p = comment.data() + kPrefix.size();
  const char* end = comment.data() + comment.size();
  auto a = std::from_chars(p, end, lo);
  if (a.ec != std::errc() || end - a.ptr < 2 || a.ptr[0] != ',' || a.ptr[1] != ' ') return false;
  auto b = std::from_chars(a.ptr + 2, end, hi);
  return b.ec == std::errc() && b.ptr < end && *b.ptr == ']';
}

}  // namespace

Result<OctreeStats> octree_stats(const std::string& path) {
  try {
    auto file = detail::load_ot_file(path);
    if (!file) return make_error(file.error());
    auto scan = detail::scan_ot_nodes(*file);
    if (!scan) return make_error(scan.error());
    OctreeStats s;
    s.tree_type = file->header.id;
    s.resolution = file->header.resolution;
    s.voxels = scan->voxels;
    s.leaves = scan->leaves;
    s.nodes = scan->nodes;
    s.file_bytes = file->bytes.size();
    auto verified = detail::verify_ot_checksum(*file);
    if (!verified) return make_error(verified.error());
    s.checksum_verified = verified.value();
    if (scan->has_ergo_range) {
      s.has_value_range = true;
      s.value_min = scan->ergo_min;
      s.value_max = scan->ergo_max;
    } else {
      for (const std::string& c : file->header.comments) {
        if (parse_color_range(c, s.value_min, s.value_max)) {
          s.has_value_range = true;
          break;
        }
      }
    }
    return s;
  } catch (const std::bad_alloc&) {
    return make_error(path + ": out of memory while reading");
  } catch (const std::exception& e) {
    return make_error(path + ": " + e.what());
  } catch (...) {
    return make_error(path + ": unexpected error while reading");
  }
}

}  // namespace csef::formats
