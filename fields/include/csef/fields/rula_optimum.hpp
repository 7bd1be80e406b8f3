// q_opt from the assessor: the RULA surrogate's global minimum inside the joint limits,
// ties broken toward a neutral posture. The paper takes q_opt "from a chosen ergonomic
// assessor"; this is that assessor's answer for the 4-DoF upper limb.
//
// Search: the surrogate on a dense grid over the limits (samples_per_axis^4 points), the best
// `seeds` grid points (plus the neutral posture clamped into the limits) refined by a
// projected compass search (+-step along each joint, halving the steps when no move helps,
// down to step_tolerance). The surrogate has plateaus (saturated tables, constant bands) and
// zero-slope points at every band centre, so the refinement is derivative-free. A move is
// taken when it lowers the surrogate by more than tie_tolerance, or when it keeps the
// surrogate within tie_tolerance of the lowest value seen and comes closer to the neutral
// posture (Euclidean in rad); among the refined candidates the lowest value wins, ties
// (within tie_tolerance) to the one closest to neutral.
#pragma once

#include "csef/fields/joint_vector.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/fields/rula_options.hpp"
#include "csef/runtime/result.hpp"

namespace csef::fields {

struct RulaOptimumSearch {
  int samples_per_axis = 15;     ///< dense grid, >= 2 per joint
  int seeds = 32;                ///< best grid points refined, >= 1
  double tie_tolerance = 1e-15;  ///< surrogate values closer than this are ties
  double step_tolerance = 1e-9;  ///< rad: the compass search stops below this step
  /// Ties go toward this posture (rad): the model's zero, arm hanging, elbow at 90 deg.
  UpperLimb4::Joints neutral = UpperLimb4::Joints::Zero();
};

/// The surrogate's minimiser over lower <= q <= upper (rad, 4 entries each), computed with
/// `options` (wrist, neck, ... and thresholds). Errors: sizes other than 4, non-finite or
/// crossed limits, invalid options or search settings.
Result<JointVector> assessor_optimum(const UpperLimb4& model, const JointVector& lower,
                                     const JointVector& upper, const RulaOptions& options = {},
                                     const RulaOptimumSearch& search = {});

}  // namespace csef::fields
