// The machinery shared by the distance transforms of the baker: visiting the grid lines of
// one axis in blocks, on OpenMP threads, and one ordinary transform pass along an axis.
// Implementation detail of distance_transform.hpp and distance_transform_region.hpp; it
// is a header only so that both can use it (no OpenMP in here).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "csef/baker/grid_spec.hpp"
#include "csef/runtime/result.hpp"

namespace csef::baker::detail {

/// Lines per block. Along a strided axis, lines j..j+15 of the same outer index are
/// neighbours in memory, so one gather reads two whole cache lines of doubles per element
/// instead of one scattered double per line (the difference is a factor of several on a
/// 64^4 grid, where the stride of axis 0 is 2 MiB).
inline constexpr int kLanes = 16;

/// No feature: the node has no finite distance (no vertex on any of its lines).
inline constexpr std::uint64_t kNoFeature = std::numeric_limits<std::uint64_t>::max();

/// Up to kLanes grid lines along one axis. Element i of lane j is the node
///   base + j * lane_stride + i * stride.
struct LineBlock {
  std::uint64_t base = 0;
  std::uint64_t stride = 1;       ///< between consecutive nodes of a line
  std::uint64_t lane_stride = 1;  ///< between the first nodes of neighbouring lanes
  int lanes = 0;                  ///< 1..kLanes
  int n = 0;                      ///< nodes per line (the axis count)

  std::uint64_t node(int lane, int i) const noexcept {
    return base + static_cast<std::uint64_t>(lane) * lane_stride +
           static_cast<std::uint64_t>(i) * stride;
  }
};

/// Calls fn(block, thread) for every block of lines along `axis`, on `threads` OpenMP
/// threads (<= 0: all), thread in 0..resolve_threads(threads)-1 (for per-thread scratch).
/// Blocks never share a node, so fn may write the nodes of its block freely.
void for_each_line_block(const GridSpec& grid, int axis, int threads,
                         const std::function<void(const LineBlock&, int thread)>& fn);

/// Copies the block's lines into buf, lane-major (lane j at buf[j * n .. j * n + n)).
template <class T>
void gather(const T* src, const LineBlock& b, T* buf) noexcept {
  if (b.stride == 1) {
    for (int j = 0; j < b.lanes; ++j)
      for (int i = 0; i < b.n; ++i) buf[j * b.n + i] = src[b.node(j, i)];
  } else {
    // Innermost loop over the lanes: contiguous in memory.
    for (int i = 0; i < b.n; ++i) {
      const T* row = src + b.node(0, i);
      for (int j = 0; j < b.lanes; ++j) buf[j * b.n + i] = row[j * b.lane_stride];
    }
  }
}

/// The inverse of gather.
template <class T>
void scatter(const T* buf, const LineBlock& b, T* dst) noexcept {
  if (b.stride == 1) {
    for (int j = 0; j < b.lanes; ++j)
      for (int i = 0; i < b.n; ++i) dst[b.node(j, i)] = buf[j * b.n + i];
  } else {
    for (int i = 0; i < b.n; ++i) {
      T* row = dst + b.node(0, i);
      for (int j = 0; j < b.lanes; ++j) row[j * b.lane_stride] = buf[j * b.n + i];
    }
  }
}

/// One exact pass along `axis` in place: values[x] <- min over the nodes p of x's line of
/// (a (x - p))^2 + values[p], with a = weight times spacing of that axis. When `features`
/// is not null it is carried along: features[x] <- features[argmin p] (kNoFeature where
/// the result is inf). Deterministic: each line is computed the same way on any thread.
void transform_pass(const GridSpec& grid, int axis, double a, double* values,
                    std::uint64_t* features, int threads);

/// Succeeds when the grid has 1..7 valid axes (finite min < max, count >= 2); otherwise the
/// error is one line naming the fault (the axis count, or the first bad axis, 1-based).
Result<void> check_grid(const GridSpec& grid);

}  // namespace csef::baker::detail
