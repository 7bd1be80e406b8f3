// From a recorded arm (recording.hpp) to the 4-DoF upper limb's joint angles q (rad), frame by
// frame: q1, q2, q3 from the humerus orientation by the model's own rotation sequence
// R_s = R_x(-q1) R_y(-q2) R_z(q3), q4 = elbow flexion - pi/2 (docs/conventions.md section 2;
// docs/motion.md, "The mapping").
//
// A rotation has two triples of this sequence (q1 + pi, pi - q2, q3 + pi, modulo 2 pi), and each
// angle may be shifted by 2 pi: of these, the one nearest the arm's joint limits is taken
// (least summed distance outside them), on a tie the one nearest the previous frame's.
// Where the arm points within 0.057 deg of straight forward or back (|cos q2| < 1e-3, the
// sequence's gimbal lock) the rotation fixes q1 and q3 apart only to its accuracy / cos q2:
// of the q1 that reproduce it to 1e-6 rad, the one nearest the previous frame's is taken.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/motion/recording.hpp"
#include "csef/runtime/result.hpp"

namespace csef::motion {

/// One arm's joint angles, frame by frame.
struct ModelTrack {
  fields::Side side = fields::Side::Right;
  std::vector<Eigen::Vector4d> q;       ///< rad, one per frame
  /// 1 where the recording did not fix the axial rotation (HumerusPose::axial_defined false)
  /// and q3 was held from the nearest frame that fixed it (0 when none did).
  std::vector<std::uint8_t> axial_held;
  /// 1 where q lies within the arm's joint limits (fields::check_within_limits).
  std::vector<std::uint8_t> within_limits;
};

/// The triple (q1, q2, q3) of R_s = R_x(-q1) R_y(-q2) R_z(q3) with q2 in [-pi/2, pi/2] and
/// q1, q3 in (-pi, pi] (the principal one). `rotation` must be a rotation.
Eigen::Vector3d principal_shoulder_angles(const Eigen::Matrix3d& rotation) noexcept;

/// The shoulder triple of `rotation` nearest the box [lower, upper] (rad, 3 entries each),
/// ties broken by nearness to `previous` (see above).
Eigen::Vector3d shoulder_angles_near(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& lower,
                                     const Eigen::Vector3d& upper,
                                     const Eigen::Vector3d& previous) noexcept;

/// The track of `arm` in the joints of `model` (whose limits pick the triple). Errors (one
/// line): the model's side differs from the arm's; a pose with a non-finite entry or a
/// rotation that is not one (|R^T R - I| > 1e-6).
Result<ModelTrack> model_joints(const ArmTrack& arm, const fields::UpperLimb4& model);

}  // namespace csef::motion
