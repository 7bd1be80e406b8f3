// Verification of a baked TSEF against an independent brute force that knows nothing of
// elbow branches, swivel angles or Euler solutions: a dense joint-space sampling (for the
// upper limb q4 from |p - p0| by the law of cosines), the samples near the target projected
// onto FK(q) = p - p0 by minimum-norm Newton steps, then walked along the self-motion
// manifold (the nullspace of J) while f_e decreases within the joint limits.
#pragma once

#include <cstdint>

#include "csef/fields/tsef.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::cli {

struct TsefVerifyOptions {
  std::uint64_t voxels = 60;  ///< random reachable voxels checked
  std::uint64_t seed = 1;
  double tolerance = 1e-3;    ///< |baked - brute| allowed (rad)
  double step_deg = 3.0;      ///< brute-force joint sampling step
};

struct TsefVerifyReport {
  std::uint64_t voxels = 0;
  double max_above = 0.0;   ///< max (baked - brute): > 0 means the bake missed the global minimum
  double max_below = 0.0;   ///< max (brute - baked): the brute force stalled (at a joint limit) where the bake did better
  double max_qstar_mismatch = 0.0;  ///< max |baked - f_e(stored q*)|: the baked value is attained by q*
  double max_fk_error = 0.0;     ///< max |FK(q*) - (p - p0)| of the stored q* (m, float32)
  double max_limit_excess = 0.0; ///< max violation of the joint limits by q* (rad)
  std::uint64_t brute_missed = 0; ///< reachable voxels where the brute force found no solution
  bool passed = false;
};

/// The TSEF definition recorded in a file (model, subject, limits, CSEF, p0, penalty).
Result<fields::TsefDefinition> tsef_definition_from_file(const formats::FieldFile& file);

/// Brute-force F_e at p (m, task frame); +inf when no sample reaches p.
double brute_force_tsef(const fields::TsefDefinition& def, const fields::TaskVector& p,
                        double step_rad);

Result<TsefVerifyReport> verify_tsef(const formats::FieldFile& file, const TsefVerifyOptions& options);

}  // namespace csef::cli
