// Verification of a baked CSEF against the analytic field rebuilt from the file's own
// metadata: the check a safety engineer runs on a file before it goes on a robot.
#pragma once

#include <cstdint>

#include "csef/fields/csef.hpp"
#include "csef/runtime/any_grid.hpp"

namespace csef::verify {

struct VerifyOptions {
  std::uint64_t samples = 20000;  ///< random points, and as many random cell midpoints
  std::uint64_t seed = 1;
  double tolerance = -1.0;  ///< max |value error| allowed (rad); < 0: the default bound
  /// A lossy file's bound on |stored - baked| (rad; its root attribute quantize_error, 0 when
  /// lossless): a multilinear lookup's weights sum to 1, so it moves the interpolated value by
  /// at most this much, and the default bound grows by it (docs/formats.md, "Lossy mode").
  double quantize_error = 0.0;
};

struct ErrorStats {
  std::uint64_t count = 0;
  double max_abs = 0.0;           ///< rad
  double mean_abs = 0.0;          ///< rad
  std::uint64_t angle_count = 0;  ///< points where both gradients are non-zero and defined
  double max_angle_deg = 0.0;
  double mean_angle_deg = 0.0;
  double p99_angle_deg = 0.0;
};

struct VerifyReport {
  ErrorStats random_points;
  ErrorStats cell_midpoints;
  double tolerance = 0.0;  ///< the tolerance applied (rad)
  double bound = 0.0;      ///< the default bound: half the weighted cell diagonal + float rounding
                           ///< + the options' quantize_error
  bool passed = false;
};

/// The default value-error bound for a multilinear lookup of a field that is 1-Lipschitz in
/// the weighted norm (every CSEF is): 0.5 ||W h|| (half the weighted cell diagonal), plus
/// float32 rounding of the stored values (2^-23 relative to max |f|).
double default_value_bound(const fields::CsefDefinition& field, const runtime::AnyGrid& grid,
                           double max_abs_value);

/// Compares grid lookups with fields::evaluate at `samples` uniform random points of the grid
/// box and at `samples` random cell midpoints (where multilinear error peaks). A negative or
/// non-finite options.quantize_error never passes.
VerifyReport verify_csef(const fields::CsefDefinition& field, const runtime::AnyGrid& grid,
                         const VerifyOptions& options);

}  // namespace csef::verify
