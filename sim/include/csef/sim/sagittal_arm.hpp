// The 2-DoF human: the paper's planar arm (section V-A, fields::PlanarArm2) as the subject's
// arm moving in its sagittal plane (docs/simulation.md, section 2). It is the 4-DoF upper
// limb with abduction q1 and humeral rotation q3 locked at 0, so its dynamics are the 4-DoF
// chain's (Winter's segments) restricted to shoulder flexion q2 and the elbow q4.
//
// The planar arm's plane is the sagittal plane with its x axis forward and its y axis
// *down*: then the paper's q_opt = (pi/4, -pi/3) is the upper arm 45 deg below the
// horizontal, forward, and the elbow flexed by 60 deg (a relaxed working posture), and the
// planar elbow angle q2 < 0 is a human elbow's flexion. With the upper-limb convention
// (docs/conventions.md: q2 = 0 the arm hanging, q4 = 0 the elbow at 90 deg):
//   planar q1 = pi/2 - q2,   planar q2 = -(q4 + pi/2).
#pragma once

#include <Eigen/Core>

#include "csef/fields/models/planar2/planar_arm2.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/sim/human_arm.hpp"

namespace csef::sim {

/// The planar joints (rad) of a sagittal 4-DoF posture (rad; q1 and q3 are ignored).
Eigen::Vector2d planar_from_limb(const Vector4& q) noexcept;
/// The 4-DoF posture (rad, q1 = q3 = 0) of planar joints (rad).
Vector4 limb_from_planar(const Eigen::Vector2d& p) noexcept;
/// The planar arm with the subject's upper arm and elbow-to-grasp lengths (m) as its links
/// and the limits (rad) of the subject's flexion q2 and elbow q4 mapped to planar joints.
fields::PlanarArm2 sagittal_planar_arm(const fields::UpperLimb4& arm);

}  // namespace csef::sim
