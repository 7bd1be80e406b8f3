// The discrete RULA score of a posture of the 4-DoF upper limb, exactly as the bands
// (rula_bands.hpp) and tables A, B, C (rula_tables.hpp) say.
//
// Upper arm = flexion band of the elevation (1-4) + (extension band - 1) + shoulder raised
// + abducted - arm supported, clamped to 1..6. In the sagittal plane (q1 = 0) the first two
// terms are RULA's flexion/extension bands verbatim (20 deg extension .. 20 deg flexion -> 1,
// > 20 deg extension -> 2, ...); out of it an arm both raised sideways and more than 20 deg
// behind the frontal plane gets the extension's +1 on top of its elevation band.
// Lower arm = band of the elbow flexion (1-2) + 1 if the hand works across the midline or
// out to the side (1-3). Score A = table A; the wrist/arm score A + muscle use + force is
// table C's row (8+ -> 8), B + muscle use + force its column (7+ -> 7).
#pragma once

#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/fields/rula_angles.hpp"
#include "csef/fields/rula_options.hpp"
#include "csef/runtime/result.hpp"

namespace csef::fields {

/// Every part of a RULA assessment.
struct RulaScore {
  RulaAngles angles;            ///< the inputs used (deg, m)
  int upper_arm_position = 1;   ///< flexion band + extension band - 1 (1-5), before adjustments
  bool abducted = false;        ///< abduction_deg > threshold
  bool across_midline = false;  ///< hand_lateral_m < -midline_m
  bool out_to_side = false;     ///< hand_lateral_m > side_threshold_m
  int upper_arm = 1;            ///< 1-6
  int lower_arm = 1;            ///< 1-3
  int wrist = 1;                ///< 1-4 (given)
  int wrist_twist = 1;          ///< 1-2 (given)
  int score_a = 1;              ///< table A, 1-9
  int wrist_arm = 1;            ///< score A + muscle use + force (table C row before the 8+ clamp)
  int score_b = 1;              ///< table B, 1-9
  int neck_trunk_leg = 1;       ///< score B + muscle use + force (column before the 7+ clamp)
  int score_c = 1;              ///< grand score, 1-7 (1-2 acceptable ... 7 change now)
};

/// RULA of posture q (rad) of the model. Errors: non-finite q, invalid options.
Result<RulaScore> rula_score(const UpperLimb4& model, const UpperLimb4::Joints& q,
                             const RulaOptions& options = {});

/// RULA from already mapped inputs (angles in deg, thresholds in m, as in RulaAngles).
/// Errors: non-finite inputs, invalid options.
Result<RulaScore> rula_score(const RulaAngles& angles, const RulaOptions& options = {});

}  // namespace csef::fields
