// RULA's angle bands for the upper arm and the lower arm (McAtamney and Corlett 1993, as
// transcribed in docs/conventions.md section 4; the +-20 deg variant, not the +-15 deg one some
// worksheets print), their discrete scores, the representative "centre" of every band and
// the smooth band functions of the surrogate. RULA speaks degrees, so this file does too.
//
// Edges: an angle exactly on a band edge takes the lower (better) score; a posture has to
// exceed an edge to enter the worse band. So 20 deg flexion scores 1, 45 deg 2, 90 deg 3,
// 60 and 100 deg of elbow flexion score 1.
#pragma once

#include <array>

namespace csef::fields {

/// Upper-arm band edges (deg): neutral within +-20, then 45 and 90 deg of flexion.
inline constexpr double kRulaUpperArmNeutralDeg = 20.0;
inline constexpr double kRulaUpperArmFlexion2Deg = 45.0;
inline constexpr double kRulaUpperArmFlexion3Deg = 90.0;
/// Lower-arm neutral band (deg of elbow flexion from full extension), edges inclusive.
inline constexpr double kRulaLowerArmLowDeg = 60.0;
inline constexpr double kRulaLowerArmHighDeg = 100.0;

/// Band centres of the upper arm's flexion (elevation) score 1, 2, 3, 4 (deg). Bounded bands
/// use their midpoint (0 for the symmetric neutral band, 32.5, 67.5); the open band "> 90"
/// uses 130, the midpoint of 90 and the model's reach of 170 deg (q1, q2 <= 17 pi / 18).
inline constexpr std::array<double, 4> kRulaUpperArmFlexionCentresDeg = {0.0, 32.5, 67.5, 130.0};
/// Band centres of the extension score 1, 2 (deg behind the frontal plane): 0 and 40, the
/// midpoint of 20 and the paper's extension limit of 60 deg (q2 >= -pi / 3).
inline constexpr std::array<double, 2> kRulaUpperArmExtensionCentresDeg = {0.0, 40.0};
/// Band centres of the lower-arm score (deg): 30 (band [0, 60), from full extension), 80
/// (band [60, 100]) and 125 (band (100, 150], 150 being the model's elbow limit).
inline constexpr std::array<double, 3> kRulaLowerArmCentresDeg = {30.0, 80.0, 125.0};

/// Upper-arm flexion band score 1-4 of the elevation of the arm's forward/frontal part (deg,
/// >= 0): <= 20 -> 1, <= 45 -> 2, <= 90 -> 3, else 4.
int rula_upper_arm_flexion_band(double elevation_deg) noexcept;
/// Upper-arm extension band score 1-2 (deg behind the frontal plane): <= 20 -> 1, else 2.
int rula_upper_arm_extension_band(double extension_deg) noexcept;
/// Lower-arm band score 1-2 of the elbow flexion (deg): 60..100 -> 1, else 2.
int rula_lower_arm_band(double elbow_flexion_deg) noexcept;

/// A smooth band function's value and its slope (per unit of the argument).
struct RulaSmooth {
  double value = 0.0;
  double slope = 0.0;
};

/// Piecewise-cubic interpolation through the knots (x[i], y[i]) (x strictly increasing):
/// smoothstep 3t^2 - 2t^3 between adjacent knots, constant beyond the end knots. Exact at
/// the knots, monotone between adjacent knots, C1 (zero slope at every knot).
RulaSmooth rula_smoothstep_knots(double x, const double* xs, const double* ys, int n) noexcept;

/// The smooth counterparts of the band scores: equal to the band score at every band centre,
/// monotone between adjacent centres.
RulaSmooth rula_upper_arm_flexion_smooth(double elevation_deg) noexcept;
RulaSmooth rula_upper_arm_extension_smooth(double extension_deg) noexcept;
RulaSmooth rula_lower_arm_smooth(double elbow_flexion_deg) noexcept;

}  // namespace csef::fields
