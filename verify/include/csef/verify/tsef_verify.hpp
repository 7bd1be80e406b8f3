// Verification of a baked TSEF against the independent brute force of tsef_brute_force.hpp,
// plus the feasibility of every stored q* (it reaches p within the limits and attains F_e).
#pragma once

#include <cstdint>

#include "csef/fields/tsef.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::verify {

struct TsefVerifyOptions {
  std::uint64_t voxels = 60;  ///< random reachable voxels checked
  std::uint64_t seed = 1;
  double tolerance = 1e-3;  ///< |baked - brute| allowed (rad)
  double step_deg = 3.0;    ///< brute-force joint sampling step
  /// A lossy file's bound on |stored - baked| of the value layer (rad; its root attribute
  /// quantize_error, 0 for a lossless file). The value checks (against the brute force and
  /// against f_e(q*)) allow it on top of `tolerance`; q* is stored exactly. Not finite or
  /// < 0: never passes.
  double quantize_error = 0.0;
};

struct TsefVerifyReport {
  std::uint64_t voxels = 0;
  double max_above = 0.0;  ///< max (baked - brute): > 0 means the bake missed the global minimum
  double max_below = 0.0;  ///< max (brute - baked): the brute force stalled (at a joint limit)
                           ///< where the bake did better
  double max_qstar_mismatch =
      0.0;                    ///< max |baked - f_e(stored q*)|: the baked value is attained by q*
  double max_fk_error = 0.0;  ///< max |FK(q*) - (p - p0)| of the stored q* (m, float32)
  double max_limit_excess = 0.0;   ///< max violation of the joint limits by q* (rad)
  std::uint64_t brute_missed = 0;  ///< reachable voxels where the brute force found no solution
  bool passed = false;
};

/// Reads the TSEF definition from the file's metadata (metadata::tsef_definition_from_file)
/// and compares `voxels` random reachable voxels with brute_force_tsef (tsef_brute_force.hpp).
Result<TsefVerifyReport> verify_tsef(const formats::FieldFile& file,
                                     const TsefVerifyOptions& options);

}  // namespace csef::verify
