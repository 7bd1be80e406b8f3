#include "csef/fields/rula_surrogate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "csef/fields/rula_bands.hpp"
#include "csef/fields/rula_tables.hpp"

namespace csef::fields {
namespace {

double beyond(double edge, double reach) noexcept {
  return edge + 0.5 * std::max(reach - edge, 0.1 * reach);
}

}  // namespace

std::array<double, 2> rula_abduction_centres_deg(double threshold_deg) noexcept {
  return {0.0, 0.5 * (threshold_deg + 90.0)};
}

std::array<double, 3> rula_hand_centres_m(double midline_m, double side_threshold_m,
                                          double reach_m) noexcept {
  return {-beyond(midline_m, reach_m), 0.0, beyond(side_threshold_m, reach_m)};
}

double rula_level(const UpperLimb4& model, const RulaOptions& options, double tau,
                  const JointVector& q) noexcept {
  Result<RulaSurrogate> s = rula_surrogate(model, q.head<4>(), options);
  return s ? s->value - tau : std::numeric_limits<double>::quiet_NaN();
}

Result<RulaSurrogate> rula_surrogate(const UpperLimb4& model, const UpperLimb4::Joints& q,
                                     const RulaOptions& options) {
  RulaAnglesJacobian jac;
  auto angles = rula_angles(model, q, options, &jac);
  if (!angles) return make_error(angles.error());
  auto s = rula_surrogate(*angles, options);
  if (!s) return s;
  s->gradient = jac.transpose() * s->d_inputs;
  return s;
}

Result<RulaSurrogate> rula_surrogate(const RulaAngles& a, const RulaOptions& o) {
  for (double v : {a.elevation_deg, a.extension_deg, a.abduction_deg, a.elbow_flexion_deg,
                   a.hand_lateral_m, a.midline_m, a.side_threshold_m, a.reach_m}) {
    if (!std::isfinite(v)) return make_error("rula_surrogate: a RULA input is not finite");
  }
  if (auto v = validate(o); !v) return make_error(v.error());

  RulaSurrogate s;
  s.angles = a;

  // Per-part smooth scores, each with its slope per unit of its own input.
  const RulaSmooth flex = rula_upper_arm_flexion_smooth(a.elevation_deg);
  const RulaSmooth ext = rula_upper_arm_extension_smooth(a.extension_deg);
  const auto ac = rula_abduction_centres_deg(o.abduction_threshold_deg);
  static constexpr double kFlag[2] = {0.0, 1.0};
  const RulaSmooth abd = rula_smoothstep_knots(a.abduction_deg, ac.data(), kFlag, 2);
  const RulaSmooth elbow = rula_lower_arm_smooth(a.elbow_flexion_deg);
  const auto hc = rula_hand_centres_m(a.midline_m, a.side_threshold_m, a.reach_m);
  static constexpr double kHand[3] = {1.0, 0.0, 1.0};
  const RulaSmooth hand = rula_smoothstep_knots(a.hand_lateral_m, hc.data(), kHand, 3);

  s.upper_arm = flex.value + ext.value - 1.0 + abd.value + (o.shoulder_raised ? 1.0 : 0.0) -
                (o.arm_supported ? 1.0 : 0.0);
  s.lower_arm = elbow.value + hand.value;

  // A~ is reported; the value comes from the composed table T = C(A + adj, column).
  const RulaTableValue ta = rula_table_a_smooth(s.upper_arm, s.lower_arm, o.wrist, o.wrist_twist);
  s.score_a = ta.value;
  s.wrist_arm = ta.value + o.muscle_use_a + o.force_a;
  s.score_b = rula_table_b(o.neck, o.trunk, o.legs);
  s.neck_trunk_leg = s.score_b + o.muscle_use_b + o.force_b;
  const RulaTableValue t = rula_grand_table_smooth(s.upper_arm, s.lower_arm, o.wrist, o.wrist_twist,
                                                   o.muscle_use_a + o.force_a, s.neck_trunk_leg);
  s.value = t.value;

  // Chain rule through U and L; the column is an integer constant.
  s.d_inputs << t.d_first * flex.slope, t.d_first * ext.slope, t.d_first * abd.slope,
      t.d_second * elbow.slope, t.d_second * hand.slope;
  return s;
}

}  // namespace csef::fields
