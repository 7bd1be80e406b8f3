#include "csef/metadata/peak_memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <limits>

#include "csef/baker/bake_tsef.hpp"
#include "csef/baker/grid_spec.hpp"

namespace csef::metadata {
namespace {

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kMiB = 1ull << 20;

// Saturating arithmetic: a plan of absurd size must compare above any limit, not wrap.
std::uint64_t add(std::uint64_t a, std::uint64_t b) { return a > kMax - b ? kMax : a + b; }
std::uint64_t mul(std::uint64_t a, std::uint64_t b) {
  return (b != 0 && a > kMax / b) ? kMax : a * b;
}

// An HDF5 file image of `raw` bytes of layers, counted twice: the core driver's buffer and
// the copy that goes to disk are alive together. Shuffle + deflate never grow float data by
// more than a fraction of a percent (deflate's stored blocks), Fletcher32 adds 4 bytes a
// chunk; 1/64 and a MiB of metadata (the chunk index, attributes, the chunk cache) cover
// both.
std::uint64_t hdf5_write_bytes(std::uint64_t raw) {
  const std::uint64_t image = add(add(raw, raw / 64), 2 * kMiB);
  return mul(image, 2);
}

}  // namespace

std::uint64_t PeakPlan::peak() const noexcept { return add(resident, std::max(bake, write)); }

std::uint64_t resident_bytes() noexcept {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long size = 0, resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  const long page = ::sysconf(_SC_PAGESIZE);
  if (n != 2 || page <= 0) return 0;
  return mul(resident, static_cast<std::uint64_t>(page));
}

PeakPlan plan_peak(const baker::ResolvedJob& job) {
  const baker::BakeJob& d = job.definition;
  PeakPlan plan;
  plan.resident = resident_bytes();
  // A job of no arms bakes nothing: only what is resident counts.
  if (job.arms.empty()) return plan;
  const auto arms = static_cast<std::uint64_t>(job.arms.size());
  const baker::ResolvedArm& first = job.arms.front();
  if (job.kind == baker::FieldKind::Tsef) {
    const fields::TsefDefinition& def = *first.tsef;
    const std::uint64_t n = first.grid.node_count();
    const auto dof = static_cast<std::uint64_t>(def.dof());
    const auto td = static_cast<std::uint64_t>(def.task_dim());
    plan.nodes = n;
    // The bake (bake_tsef.hpp): value, runner_up, q_star, gradient as float; count,
    // reachable, best branch as bytes. Its file image (tsef_file.hpp): the same floats and
    // count, reachable and branch_switch widened to float, plus the switch flags' bytes.
    // Every arm's bake is held until all are converted.
    const std::uint64_t bake = mul(n, 4 * (2 + dof + td) + 3);
    const std::uint64_t file = mul(n, 4 * (5 + dof + td) + 1);
    plan.bake = mul(add(bake, file), arms);
    // Writing: every arm's file image, one HDF5 image at a time, then (3-D) one OctoMap tree
    // at a time with its serialised bytes: at most a leaf per voxel, ~40 bytes a node with
    // the allocator's overhead, inner nodes (1/7 more), and the bytes of the .ot file.
    std::uint64_t write = hdf5_write_bytes(mul(n, 4 * (5 + dof + td)));
    if (d.octomap && td == 3) write = std::max(write, mul(n, 96));
    plan.write = add(mul(file, arms), write);
    return plan;
  }
  // Every arm's grid has the job's node counts (the limits do not change them).
  const std::uint64_t n = first.grid.node_count();
  const auto dim = static_cast<std::uint64_t>(first.grid.dim());
  plan.nodes = n;
  // The baked values (and gradients) move into the file image: one copy per arm.
  const std::uint64_t file = mul(n, 4 * (1 + (d.store_gradient ? dim : 0)));
  // An assessor region's bake also holds the sampled level (double), the transform's node
  // arrays (distance, feature index, the crossings' per-axis distances) and, for the
  // gradient, the central differences: 64 bytes a node on top of its result, measured
  // (docs/hardening.md, "Memory") and kept below by the test.
  const std::uint64_t scratch = job.region_from_assessor() ? mul(n, 64) : 0;
  plan.bake = add(mul(file, arms), scratch);
  plan.write = add(mul(file, arms), hdf5_write_bytes(file));
  return plan;
}

Result<void> check_peak(const baker::BakeJob& job, const PeakPlan& plan, std::uint64_t max_memory) {
  if (plan.peak() <= max_memory) return {};
  return make_error(job.path + ": a bake of " + std::to_string(plan.nodes) + " nodes needs up to " +
                    baker::format_bytes(plan.peak()) + " at its peak (" +
                    baker::format_bytes(plan.resident) + " resident, " +
                    baker::format_bytes(plan.bake) + " baking, " + baker::format_bytes(plan.write) +
                    " writing), max_memory allows " + baker::format_bytes(max_memory));
}

}  // namespace csef::metadata
