// The memory a bake job needs at its peak, planned before anything is baked, so that
// max_memory bounds the process's peak resident size and not only the baked arrays: what
// the process holds already, the bake's arrays and scratch, the file images (all arms are
// baked before the first file is written), the HDF5 file built in memory and its copy on
// the way to disk, and a TSEF's OctoMap trees. Every term is an upper bound (the image is
// counted uncompressed); the test measures the real peak of csef and tsef bakes against it
// (docs/hardening.md, "Memory").
#pragma once

#include <cstdint>

#include "csef/baker/bake_job.hpp"
#include "csef/baker/resolved_job.hpp"
#include "csef/runtime/result.hpp"

namespace csef::metadata {

/// The planned peak of write_job(job), bytes.
struct PeakPlan {
  std::uint64_t nodes = 0;     ///< grid nodes (voxels) of one arm
  std::uint64_t resident = 0;  ///< already resident in this process when planned (bytes)
  std::uint64_t bake = 0;      ///< peak of the baking phase (all arms' arrays, scratch; bytes)
  std::uint64_t write = 0;     ///< peak of the writing phase (images in memory, trees; bytes)
  std::uint64_t peak() const noexcept;  ///< resident + max(bake, write), saturating (bytes)
};

/// Bytes resident in this process now (/proc/self/statm), 0 when it cannot be read.
std::uint64_t resident_bytes() noexcept;

/// Plans the peak of write_job(job) (store_gradient from the job's definition), from the
/// resolved grids (resolve_job checked them, so planning cannot fail).
PeakPlan plan_peak(const baker::ResolvedJob& job);

/// Ok when plan.peak() <= max_memory; else one line "<job.path>: a bake of N nodes needs up
/// to X at its peak (R resident, B baking, W writing), max_memory allows M".
Result<void> check_peak(const baker::BakeJob& job, const PeakPlan& plan, std::uint64_t max_memory);

}  // namespace csef::metadata
