#include "distance_transform_passes.hpp"

#include <omp.h>

#include <algorithm>

#include "csef/baker/distance_transform_1d.hpp"
#include "csef/baker/parallel_nodes.hpp"

namespace csef::baker::detail {

void for_each_line_block(const GridSpec& grid, int axis, int threads,
                         const std::function<void(const LineBlock&, int)>& fn) {
  std::uint64_t outer = 1, stride = 1;
  for (int i = 0; i < axis; ++i) outer *= static_cast<std::uint64_t>(grid.axes[i].count);
  for (int i = axis + 1; i < grid.dim(); ++i)
    stride *= static_cast<std::uint64_t>(grid.axes[i].count);
  const int n = grid.axes[axis].count;
  const auto len = static_cast<std::uint64_t>(n);
  constexpr auto lanes = static_cast<std::uint64_t>(kLanes);

  // Along the fastest axis the lines are contiguous and neighbouring lines follow each
  // other; along any other axis a block is kLanes neighbouring columns of one slab.
  const std::uint64_t chunks = stride == 1 ? 1 : (stride + lanes - 1) / lanes;
  const std::uint64_t blocks = stride == 1 ? (outer + lanes - 1) / lanes : outer * chunks;

  // Dynamic schedule: the machine is shared, and the result does not depend on who
  // computes a block.
#pragma omp parallel for schedule(dynamic, 8) num_threads(resolve_threads(threads))
  for (std::int64_t ib = 0; ib < static_cast<std::int64_t>(blocks); ++ib) {
    const auto b = static_cast<std::uint64_t>(ib);
    LineBlock block;
    block.n = n;
    if (stride == 1) {
      block.base = b * lanes * len;
      block.stride = 1;
      block.lane_stride = len;
      block.lanes = static_cast<int>(std::min(lanes, outer - b * lanes));
    } else {
      const std::uint64_t o = b / chunks, c = b % chunks;
      block.base = o * len * stride + c * lanes;
      block.stride = stride;
      block.lane_stride = 1;
      block.lanes = static_cast<int>(std::min(lanes, stride - c * lanes));
    }
    fn(block, omp_get_thread_num());
  }
}

namespace {

// Per-thread buffers of transform_pass, sized on the first block and then reused.
struct PassScratch {
  std::vector<double> values;
  std::vector<std::uint64_t> features, features_out;
  std::vector<int> argmin;
  EnvelopeScratch envelope;
};

}  // namespace

void transform_pass(const GridSpec& grid, int axis, double a, double* values,
                    std::uint64_t* features, int threads) {
  std::vector<PassScratch> scratch(static_cast<std::size_t>(resolve_threads(threads)));
  for_each_line_block(grid, axis, threads, [&](const LineBlock& b, int thread) {
    PassScratch& s = scratch[static_cast<std::size_t>(thread)];
    const auto size = static_cast<std::size_t>(kLanes) * static_cast<std::size_t>(b.n);
    if (s.values.size() < size) {
      s.values.resize(size);
      s.features.resize(size);
      s.features_out.resize(size);
      s.argmin.resize(static_cast<std::size_t>(b.n));
    }
    // Contiguous lines (the fastest axis) are transformed where they are; strided ones are
    // gathered into lane-major buffers once, transformed, and scattered back once.
    const bool direct = b.stride == 1;
    if (!direct) gather(values, b, s.values.data());
    if (features) gather(features, b, s.features.data());
    for (int j = 0; j < b.lanes; ++j) {
      const auto off = static_cast<std::ptrdiff_t>(j) * b.n;
      double* line = direct ? values + b.node(j, 0) : s.values.data() + off;
      envelope_1d(line, b.n, a, features ? s.argmin.data() : nullptr, s.envelope);
      if (features) {
        const std::uint64_t* in = s.features.data() + off;
        std::uint64_t* out = s.features_out.data() + off;
        for (int i = 0; i < b.n; ++i) out[i] = s.argmin[i] < 0 ? kNoFeature : in[s.argmin[i]];
      }
    }
    if (!direct) scatter(s.values.data(), b, values);
    if (features) scatter(s.features_out.data(), b, features);
  });
}

Result<void> check_grid(const GridSpec& grid) {
  const int d = grid.dim();
  if (d < 1 || d > 7) return make_error("grid: " + std::to_string(d) + " axes, need 1 to 7");
  for (int i = 0; i < d; ++i)
    if (!grid.axes[i].valid())
      return make_error("grid axis " + std::to_string(i + 1) +
                        ": needs finite min < max and count >= 2");
  return {};
}

}  // namespace csef::baker::detail
