// Verification of an assessor-based CSEF (Omega = {surrogate <= tau}, baked through the
// distance transform), each check against a reference rebuilt from the file's own metadata
// (docs/distance_transform.md, "What csef verify checks"):
//   1. the stated set: at random nodes, the value is the weighted distance to the sampled
//      region S (inside nodes and edge crossings of the surrogate on the file's grid),
//      found by exhaustive search, to float rounding; and never more than the distance to
//      the nearest inside node;
//   2. the Lipschitz property on every node pair within two cells (weighted metric);
//   3. the region: against the same construction on a grid `refine` times finer, within
//      the discretisation bound between the two sampled sets (derived, not a margin).
#pragma once

#include <cstdint>
#include <string>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"
#include "csef/verify/lipschitz_check.hpp"

namespace csef::verify {

struct RegionVerifyOptions {
  std::uint64_t nodes = 2000;  ///< random grid nodes checked (each by exhaustive search)
  int refine = 2;              ///< the reference grid has (n - 1) * refine + 1 nodes per axis
  std::uint64_t seed = 1;
  double tolerance = -1.0;  ///< check 3: max |error| (rad); < 0: the derived bound
  int threads = 0;          ///< for sampling the region and the Lipschitz check
  /// A lossy file's bound on |stored - baked| (weighted rad; its root attribute
  /// quantize_error, 0 for a lossless file, docs/formats.md "Lossy mode"). Every check allows
  /// it on each stored value it reads: checks 1 and 3 once, a Lipschitz pair twice. A node
  /// inside Omega still has to hold exactly 0 (the rounding keeps 0). Not finite or < 0:
  /// never passes.
  double quantize_error = 0.0;
};

struct RegionVerifyReport {
  std::uint64_t nodes = 0;      ///< nodes checked
  std::uint64_t crossings = 0;  ///< edge crossings of the file's grid (the set S's boundary part)
  std::uint64_t boundary_points = 0;  ///< edge crossings of the reference grid
  std::uint64_t inside_mismatch = 0;  ///< unsigned fields: nodes inside Omega whose value is not 0

  // 1. the stated set
  double set_max_abs = 0.0;        ///< max |f - distance to S| (weighted rad)
  std::uint64_t set_mismatch = 0;  ///< nodes beyond float rounding of it
  std::uint64_t above_inside_nodes =
      0;  ///< nodes whose |f| exceeds the distance to the nearest node of the other side

  // 2. Lipschitz
  LipschitzReport lipschitz;

  // 3. the region, against the finer sampling (r its distance)
  double max_above = 0.0;  ///< max f - r (weighted rad)
  double max_below = 0.0;  ///< max r - f (weighted rad)
  double bound_above =
      0.0;  ///< derived bound of f - r: max over reference crossings of the distance to S
  double bound_below = 0.0;  ///< derived bound of r - f: max over crossings of the distance to the
                             ///< nearest reference crossing on their edge
  double a_max = 0.0;        ///< max_i w_i h_i: a priori bound_below <= a_max
  double delta = 0.0;        ///< weighted cell diagonal
  std::uint64_t region_mismatch = 0;  ///< nodes outside the bounds (or the user's tolerance)
  double max_abs = 0.0;               ///< max |f - r| (weighted rad)
  double mean_abs = 0.0;              ///< mean |f - r|
  double tolerance = 0.0;  ///< the user's |f - r| tolerance, or < 0 for the derived bounds
  bool passed = false;
};

/// Rebuilds the subject's arm, the RULA options, tau, weights and sign from the file's
/// attributes and runs the three checks. Errors name the missing or malformed attribute,
/// or the node where the surrogate is not finite.
Result<RegionVerifyReport> verify_assessor_field(const formats::FieldFile& file,
                                                 const RegionVerifyOptions& options);

}  // namespace csef::verify
