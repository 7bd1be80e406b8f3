// Verification of an assessor-based CSEF (Omega = {surrogate <= tau}, baked through the
// distance transform) against an independent brute force: the region re-sampled on a finer
// grid from the file's own metadata, and the weighted distance from each checked node to the
// nearest fine boundary node, by exhaustive search.
#pragma once

#include <cstdint>
#include <string>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::verify {

struct RegionVerifyOptions {
  std::uint64_t nodes = 2000;  ///< random grid nodes checked (each by exhaustive search)
  int refine = 2;              ///< the reference grid has (n - 1) * refine + 1 nodes per axis
  std::uint64_t seed = 1;
  double tolerance = -1.0;     ///< max |error| (rad); < 0: the default bound
  int threads = 0;             ///< for sampling the reference region
};

struct RegionVerifyReport {
  std::uint64_t nodes = 0;           ///< nodes checked
  std::uint64_t boundary_points = 0; ///< fine boundary nodes in the reference
  std::uint64_t inside_mismatch = 0; ///< unsigned fields: nodes inside Omega whose value is not 0
  double max_abs = 0.0;              ///< rad
  double mean_abs = 0.0;             ///< rad
  double bound = 0.0;                ///< default tolerance: delta + delta_fine (weighted cell diagonals)
  double tolerance = 0.0;
  bool passed = false;
};

/// Rebuilds the subject's arm, the RULA options, tau, weights and sign from the file's
/// attributes and compares. Errors name the missing or malformed attribute.
Result<RegionVerifyReport> verify_assessor_field(const formats::FieldFile& file,
                                                 const RegionVerifyOptions& options);

}  // namespace csef::verify
