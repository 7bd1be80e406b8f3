// Synthetic "tsef" fields for the OctoMap tests: grids aligned to OctoMap voxels, built in
// code from a reachability predicate and a value function of the voxel centre (m).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>

#include "csef/formats/field_file.hpp"

namespace csef::formats::test {

/// A grid of voxels k0[a] .. k0[a] + n[a] - 1 per axis at resolution r: node coordinates
/// (k + 0.5) r, as the OctoMap writers require.
struct TsefGrid {
  double r = 0.02;                       ///< m
  std::array<int, 3> k0{-12, -12, -12};  ///< voxel index of node 0 per axis
  std::array<int, 3> n{24, 24, 24};      ///< nodes per axis

  double centre(int axis, int i) const {
    return (k0[static_cast<std::size_t>(axis)] + i + 0.5) * r;
  }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(i) * static_cast<std::size_t>(n[1]) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n[2]) +
           static_cast<std::size_t>(k);
  }
};

using ReachFn = std::function<bool(double x, double y, double z)>;
using ValueFn = std::function<float(double x, double y, double z)>;

/// kind "tsef", axes x/y/z (m), layers value (rad; `penalty` where unreachable) and
/// reachable (1/0).
FieldFile make_tsef(const TsefGrid& g, const ReachFn& reachable, const ValueFn& value,
                    float penalty = 10.0f);

/// The penalty used by the sample fields.
inline constexpr float kPenalty = 10.0f;
/// Value of the constant block of sample_tsef.
inline constexpr float kBlockValue = 0.75f;

/// True inside the constant block of sample_tsef: voxels k = 0..7 on every axis (one whole
/// octant of depth 13, so it prunes to a single leaf).
bool in_block(const TsefGrid& g, double x, double y, double z);

/// The default grid: reachable = inside a sphere of radius 0.2 m around the shoulder (a
/// smooth F_e there) or inside the constant block (F_e = kBlockValue).
FieldFile sample_tsef(const TsefGrid& g = {});

/// F_e of sample_tsef outside the block (rad).
float smooth_value(double x, double y, double z);

/// Reads a whole file.
std::string read_bytes(const std::string& path);
/// Writes `bytes` to `path` (replacing it).
void write_bytes(const std::string& path, const std::string& bytes);

}  // namespace csef::formats::test
