// The mapping from the 4-DoF upper limb's joint angles (models/upper_limb4/upper_limb4.hpp)
// to RULA's inputs.
//
// With u the upper arm's unit direction (shoulder to elbow) in the unmirrored right-arm
// frame, split into forward u_f = sin q2, lateral-outward u_l = sin q1 cos q2 and downward
// u_d = cos q1 cos q2 components (the left arm, the mirror image, gives the same numbers):
//
// - elevation (deg): the angle from hanging straight down of the arm's forward/frontal part,
//   atan2(sqrt(max(u_f, 0)^2 + u_l^2), u_d). In front of the frontal plane this is the
//   arm's full elevation (the angle between arm and trunk, which sets the shoulder's load,
//   whatever the plane of elevation); behind it, the backward component is left to
//   "extension" and the elevation is that of the frontal projection, |q1|. RULA's flexion
//   bands apply to it. In the sagittal plane (q1 = 0) it is max(q2, 0), RULA's flexion.
// - extension (deg): how far the arm points behind the frontal plane, asin(max(-u_f, 0)),
//   which is max(-q2, 0); RULA's extension band applies to it.
// - abduction (deg): the arm's angle out of the sagittal plane, outward positive,
//   atan2(u_l, sqrt(u_f^2 + u_d^2)); compared with a threshold for RULA's "abducted".
// - elbow flexion (deg): theta_e = q4 + 90, from full extension; RULA's lower-arm bands.
// - hand lateral offset (m): the grasp point's outward offset from the shoulder
//   (-y for the right arm, +y for the left); across the midline below -midline_m, out to
//   the side above side_threshold_m.
//
// Why not the sagittal projection atan2(u_f, u_d)? It reads an arm held out sideways as
// hanging (0 deg), is undefined when the arm points straight sideways, and swings from
// ~27 to 90 deg between q = (80, 5) and (90, 5) deg; the elevation is well defined and smooth
// on the whole joint box except the cone at "hanging down", where the surrogate's band
// functions are flat.
#pragma once

#include <Eigen/Core>

#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/fields/rula_options.hpp"
#include "csef/runtime/result.hpp"

namespace csef::fields {

/// RULA's inputs from one posture, and the subject-scaled thresholds that were used.
struct RulaAngles {
  double elevation_deg = 0.0;      ///< forward/frontal elevation of the upper arm, [0, 180]
  double extension_deg = 0.0;      ///< upper arm behind the frontal plane, [0, 90]
  double abduction_deg = 0.0;      ///< upper arm out of the sagittal plane, [-90, 90]
  double elbow_flexion_deg = 0.0;  ///< theta_e = q4 + 90 deg, from full extension
  double hand_lateral_m = 0.0;     ///< outward offset of the hand from the shoulder (m)
  double midline_m = 0.0;          ///< shoulder-to-midline distance used (m)
  double side_threshold_m = 0.0;   ///< out-to-the-side threshold used (m)
  double reach_m = 0.0;            ///< L1 + L2 (m): where the open hand bands are centred

  /// Signed flexion (+) / extension (-) of the upper arm (deg); in the sagittal plane, q2.
  double flexion_deg() const noexcept { return elevation_deg - extension_deg; }
};

/// d (elevation, extension, abduction, elbow flexion [deg], hand lateral [m]) / d q [rad].
using RulaAnglesJacobian = Eigen::Matrix<double, 5, 4>;

/// Maps a posture q (rad) to RULA's inputs. When jacobian is given it receives the analytic
/// derivatives; where an angle is not differentiable (elevation at hanging straight down,
/// abduction with the arm pointing straight sideways, the max(., 0) at the frontal plane)
/// it receives a one-sided or zero value, which the flat band functions make harmless.
/// Errors: non-finite q, invalid options.
Result<RulaAngles> rula_angles(const UpperLimb4& model, const UpperLimb4::Joints& q,
                               const RulaOptions& options = {},
                               RulaAnglesJacobian* jacobian = nullptr);

}  // namespace csef::fields
