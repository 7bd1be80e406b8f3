// What a RULA assessment of the 4-DoF upper limb needs beyond the joint angles: the
// thresholds of the angle mapping (rula_angles.hpp) and the RULA inputs the model cannot
// see (shoulder raised, arm supported, wrist, neck, trunk, legs, muscle use and force),
// with defaults that leave the score to the modelled joints.
#pragma once

#include "csef/runtime/result.hpp"

namespace csef::fields {

struct RulaOptions {
  // ---- angle mapping
  /// The upper arm counts as abducted when its angle from the sagittal plane (outward)
  /// exceeds this (deg, in [0, 90)). 20 deg: the same tolerance as RULA's neutral band.
  double abduction_threshold_deg = 20.0;
  /// Shoulder centre to body midline (m, > 0); the hand works across the midline when it is
  /// further than this medially of the shoulder. Negative: 0.13 H (half a biacromial
  /// breadth of about 0.26 H), H = L1 / 0.186 the height implied by Winter's fractions.
  double shoulder_half_width_m = -1.0;
  /// The hand works out to the side when it is further than this laterally of the shoulder
  /// (m, >= 0). Negative: 0.05 H, about the deltoid's lateral extent beyond the joint centre.
  double side_threshold_m = -1.0;

  // ---- group A inputs the model does not have
  bool shoulder_raised = false;  ///< +1 on the upper arm
  bool arm_supported = false;    ///< -1 on the upper arm (arm supported or person leaning)
  int wrist = 1;                 ///< wrist score 1-4, its "bent from the midline" +1 included
  int wrist_twist = 1;           ///< 1 mid-range, 2 at or near the end of range
  int muscle_use_a = 0;          ///< 0 or 1, added to posture score A
  int force_a = 0;               ///< 0-3, added to posture score A

  // ---- group B (neck, trunk, legs), for table B
  int neck = 1;          ///< 1-6 (with its adjustments)
  int trunk = 1;         ///< 1-6 (with its adjustments)
  int legs = 1;          ///< 1-2
  int muscle_use_b = 0;  ///< 0 or 1, added to posture score B
  int force_b = 0;       ///< 0-3, added to posture score B
};

/// Checks every option's range; the error names the first option at fault.
Result<void> validate(const RulaOptions& options);

}  // namespace csef::fields
