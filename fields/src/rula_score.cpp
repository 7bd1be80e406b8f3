#include "csef/fields/rula_score.hpp"

#include <algorithm>
#include <cmath>

#include "csef/fields/rula_bands.hpp"
#include "csef/fields/rula_tables.hpp"

namespace csef::fields {

Result<RulaScore> rula_score(const UpperLimb4& model, const UpperLimb4::Joints& q,
                             const RulaOptions& options) {
  auto angles = rula_angles(model, q, options);
  if (!angles) return make_error(angles.error());
  return rula_score(*angles, options);
}

Result<RulaScore> rula_score(const RulaAngles& a, const RulaOptions& o) {
  for (double v : {a.elevation_deg, a.extension_deg, a.abduction_deg, a.elbow_flexion_deg,
                   a.hand_lateral_m, a.midline_m, a.side_threshold_m}) {
    if (!std::isfinite(v)) return make_error("rula_score: a RULA input is not finite");
  }
  if (auto v = validate(o); !v) return make_error(v.error());

  RulaScore s;
  s.angles = a;
  s.upper_arm_position = rula_upper_arm_flexion_band(a.elevation_deg) +
                         rula_upper_arm_extension_band(a.extension_deg) - 1;
  s.abducted = a.abduction_deg > o.abduction_threshold_deg;
  s.upper_arm = std::clamp(s.upper_arm_position + (o.shoulder_raised ? 1 : 0) +
                               (s.abducted ? 1 : 0) - (o.arm_supported ? 1 : 0),
                           1, 6);
  s.across_midline = a.hand_lateral_m < -a.midline_m;
  s.out_to_side = a.hand_lateral_m > a.side_threshold_m;
  s.lower_arm =
      rula_lower_arm_band(a.elbow_flexion_deg) + ((s.across_midline || s.out_to_side) ? 1 : 0);
  s.wrist = o.wrist;
  s.wrist_twist = o.wrist_twist;
  s.score_a = rula_table_a(s.upper_arm, s.lower_arm, s.wrist, s.wrist_twist);
  s.wrist_arm = s.score_a + o.muscle_use_a + o.force_a;
  s.score_b = rula_table_b(o.neck, o.trunk, o.legs);
  s.neck_trunk_leg = s.score_b + o.muscle_use_b + o.force_b;
  s.score_c = rula_table_c(s.wrist_arm, s.neck_trunk_leg);
  return s;
}

}  // namespace csef::fields
