// Why exact keys: OctoMap's voxel k along an axis spans [k r, (k + 1) r) with its centre at
// (k + 0.5) r. A grid whose nodes sit at those centres maps node i to key first + i with no
// resampling, so the tree holds exactly the baked values and reads back onto the same nodes.
// A grid off by a fraction of a voxel would need interpolation, which the writers refuse to
// do silently: they ask for an aligned bake instead.
#include "octomap_voxels.hpp"

#include <cmath>
#include <string>

#include "octomap_text.hpp"

namespace csef::formats::detail {
namespace {

std::string axis_label(const AxisInfo& a) { return "axis '" + a.name + "'"; }

// k of the voxel whose centre is nearest to `coord`, and whether `coord` is within the
// tolerance of that centre. Works in double; |coord / r| is bounded by the caller.
struct Centre {
  double k = 0.0;
  double offset = 0.0;  // coord - (k + 0.5) r, m
};
Centre nearest_centre(double coord, double r) {
  Centre c;
  c.k = std::round(coord / r - 0.5);
  c.offset = coord - (c.k + 0.5) * r;
  return c;
}

}  // namespace

Result<VoxelBox> voxel_box(const std::vector<AxisInfo>& axes) {
  if (axes.size() != 3) {
    return make_error("field has " + std::to_string(axes.size()) +
                      " axes; an OctoMap tree needs 3 (x, y, z)");
  }
  VoxelBox box;
  const double r = axes[0].axis.spacing();
  if (!(std::isfinite(r) && r > 0.0)) {
    return make_error(axis_label(axes[0]) + ": invalid spacing " + octo_fmt(r));
  }
  box.resolution = r;
  const double tol = kAlignmentTolerance * r;
  for (int a = 0; a < 3; ++a) {
    const AxisInfo& info = axes[static_cast<std::size_t>(a)];
    const runtime::Axis& ax = info.axis;
    const double h = ax.spacing();
    if (!(std::fabs(h - r) <= tol)) {
      return make_error(
          axis_label(info) + ": spacing " + octo_fmt(h) + " differs from the " +
          axis_label(axes[0]) + " spacing " + octo_fmt6(r) +
          " (OctoMap voxels are cubes: x, y and z need one spacing, within 1e-6 of it)");
    }
    // Range first, so that the integer conversions below cannot overflow.
    const double k_lo = std::floor(ax.min / r);
    const double k_hi = std::floor(ax.max / r);
    if (!(k_lo >= kOctreeMinK && k_hi <= kOctreeMaxK)) {
      return make_error(axis_label(info) + ": nodes from " + octo_fmt(ax.min) + " to " +
                        octo_fmt(ax.max) + " leave OctoMap's 16-bit key range (voxel index k in [" +
                        std::to_string(kOctreeMinK) + ", " + std::to_string(kOctreeMaxK) +
                        "], i.e. coordinates in [" + octo_fmt6(kOctreeMinK * r) + ", " +
                        octo_fmt6((kOctreeMaxK + 1.0) * r) + ") at r = " + octo_fmt6(r) + ")");
    }
    const Centre first = nearest_centre(ax.min, r);
    if (!(std::fabs(first.offset) <= tol)) {
      return make_error(axis_label(info) + ": node 0 at " + octo_fmt(ax.min) +
                        " is not an OctoMap voxel centre (k + 0.5) * " + octo_fmt6(r) +
                        " (off by " + octo_fmt6(first.offset) +
                        "; the tolerance is 1e-6 of the spacing)");
    }
    // The last node catches spacings that agree within the tolerance but drift over the axis.
    const Centre last = nearest_centre(ax.max, r);
    if (!(std::fabs(last.offset) <= tol) || last.k - first.k != ax.count - 1.0) {
      return make_error(axis_label(info) + ": node " + std::to_string(ax.count - 1) + " at " +
                        octo_fmt(ax.max) + " is not the voxel centre " +
                        octo_fmt6((first.k + ax.count - 1 + 0.5) * r) +
                        " (the spacing drifts from " + octo_fmt6(r) + ")");
    }
    if (first.k < kOctreeMinK || last.k > kOctreeMaxK) {  // rounding at the range ends
      return make_error(axis_label(info) + ": voxel index k from " + octo_fmt(first.k) + " to " +
                        octo_fmt(last.k) + " leaves OctoMap's 16-bit key range [" +
                        std::to_string(kOctreeMinK) + ", " + std::to_string(kOctreeMaxK) + "]");
    }
    box.first_key[static_cast<std::size_t>(a)] =
        static_cast<std::uint16_t>(static_cast<int>(first.k) + kOctreeKeyOffset);
    box.count[static_cast<std::size_t>(a)] = ax.count;
  }
  return box;
}

Result<TsefVoxels> check_tsef_for_octree(const FieldFile& tsef, const OctreeOptions& options) {
  if (auto r = validate_field(tsef); !r) return make_error(r.error());
  if (tsef.kind != "tsef") {
    return make_error("kind is '" + tsef.kind +
                      "', expected 'tsef' (an OctoMap tree holds a task-space field)");
  }
  if (!(std::isfinite(options.quantum) && options.quantum >= 0.0)) {
    return make_error("quantum " + octo_fmt(options.quantum) +
                      " is invalid (need a finite value >= 0 rad; 0 = no quantisation)");
  }
  auto box = voxel_box(tsef.axes);
  if (!box) return make_error(box.error());

  const Layer* reach = nullptr;
  for (const Layer& l : tsef.extra_layers) {
    if (l.name == kReachableLayer) reach = &l;
  }
  if (reach == nullptr) {
    return make_error(
        std::string("extra layer '") + kReachableLayer +
        "' is missing (1 = reachable, 0 = not; only reachable voxels enter the tree)");
  }
  if (reach->components != 1) {
    return make_error(std::string("layer '") + kReachableLayer + "' has " +
                      std::to_string(reach->components) + " components, expected 1");
  }
  TsefVoxels out;
  out.box = *box;
  out.value = &tsef.value.data;
  out.reachable = &reach->data;
  for (std::size_t i = 0; i < reach->data.size(); ++i) {
    const float m = reach->data[i];
    if (m == 1.0f) {
      ++out.reachable_count;
    } else if (m != 0.0f) {
      return make_error(std::string("layer '") + kReachableLayer + "' has the value " +
                        octo_fmt(m) + " at node " + std::to_string(i) + "; expected 0 or 1");
    }
  }
  if (out.reachable_count == 0) {
    return make_error(std::string("no node is reachable (layer '") + kReachableLayer +
                      "' is all 0): the tree would be empty");
  }
  return out;
}

}  // namespace csef::formats::detail
