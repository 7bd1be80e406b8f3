#include "csef/fields/rula_bands.hpp"

namespace csef::fields {

int rula_upper_arm_flexion_band(double elevation_deg) noexcept {
  if (elevation_deg <= kRulaUpperArmNeutralDeg) return 1;
  if (elevation_deg <= kRulaUpperArmFlexion2Deg) return 2;
  if (elevation_deg <= kRulaUpperArmFlexion3Deg) return 3;
  return 4;
}

int rula_upper_arm_extension_band(double extension_deg) noexcept {
  return extension_deg <= kRulaUpperArmNeutralDeg ? 1 : 2;
}

int rula_lower_arm_band(double elbow_flexion_deg) noexcept {
  return (elbow_flexion_deg >= kRulaLowerArmLowDeg && elbow_flexion_deg <= kRulaLowerArmHighDeg)
             ? 1
             : 2;
}

RulaSmooth rula_smoothstep_knots(double x, const double* xs, const double* ys, int n) noexcept {
  if (!(x > xs[0])) return {ys[0], 0.0};  // NaN takes the first knot: defined output
  if (x >= xs[n - 1]) return {ys[n - 1], 0.0};
  int i = 0;
  while (x >= xs[i + 1]) ++i;
  const double h = xs[i + 1] - xs[i];
  const double t = (x - xs[i]) / h;
  const double dy = ys[i + 1] - ys[i];
  return {ys[i] + dy * t * t * (3.0 - 2.0 * t), dy * 6.0 * t * (1.0 - t) / h};
}

RulaSmooth rula_upper_arm_flexion_smooth(double elevation_deg) noexcept {
  static constexpr double ys[4] = {1.0, 2.0, 3.0, 4.0};
  return rula_smoothstep_knots(elevation_deg, kRulaUpperArmFlexionCentresDeg.data(), ys, 4);
}

RulaSmooth rula_upper_arm_extension_smooth(double extension_deg) noexcept {
  static constexpr double ys[2] = {1.0, 2.0};
  return rula_smoothstep_knots(extension_deg, kRulaUpperArmExtensionCentresDeg.data(), ys, 2);
}

RulaSmooth rula_lower_arm_smooth(double elbow_flexion_deg) noexcept {
  static constexpr double ys[3] = {2.0, 1.0, 2.0};
  return rula_smoothstep_knots(elbow_flexion_deg, kRulaLowerArmCentresDeg.data(), ys, 3);
}

}  // namespace csef::fields
