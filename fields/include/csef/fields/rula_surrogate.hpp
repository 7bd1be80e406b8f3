// A continuous, differentiable surrogate of the RULA grand score on the 4-DoF upper limb
// (the project's own construction, not DULA/dREBA):
//
//   upper arm  U = F(elevation) + G(extension) - 1 + A(abduction) + raised - supported
//   lower arm  L = E(elbow flexion) + H(hand lateral offset)
//   score      S = T~(U, L),  T(u, l) = C(A(u, l; wrist, twist) + muscle_a + force_a,
//                                       B + muscle_b + force_b) at integer u, l
//
// F, G, E are the band scores interpolated through the band centres (rula_bands.hpp), A and
// H the 0/1 flags interpolated through their bands' centres, each by smoothstep between
// adjacent centres and constant beyond the end ones; T~ is the composed integer table T
// interpolated by smoothstep-weighted bilinear interpolation (rula_grand_table_smooth),
// whose replicated borders also do RULA's clamps (upper arm 1..6; rows 8+ inside T).
//
// Properties: equal to rula_score's grand score whenever every input sits at a band centre
// (every part is then the integer band score and the interpolated tables are exact there);
// monotone in each input between adjacent centres (every piece is monotone and tables A, C
// are non-decreasing in each index); C1 on the whole joint box (smoothstep has zero slope at
// every knot and integer index, which also absorbs the kinks of the angle mapping: the cone
// at hanging down, max(u_f, 0) at the frontal plane). The gradient dS/dq is analytic.
#pragma once

#include <array>

#include <Eigen/Core>

#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/fields/rula_angles.hpp"
#include "csef/fields/rula_options.hpp"
#include "csef/runtime/result.hpp"

namespace csef::fields {

/// The surrogate's value, its parts and its derivatives.
struct RulaSurrogate {
  RulaAngles angles;       ///< the inputs used
  double upper_arm = 1.0;  ///< U (continuous, before the table's 1..6 clamp)
  double lower_arm = 1.0;  ///< L (continuous, 1..3)
  double score_a = 1.0;    ///< table A interpolated at (U, L), for reporting
  double wrist_arm = 1.0;  ///< score_a + muscle use + force, for reporting
  int score_b = 1;         ///< table B (integers: the model has no neck, trunk, legs)
  int neck_trunk_leg = 1;  ///< B + muscle use + force (table C's column)
  double value = 1.0;      ///< S, the smooth grand score in [1, 7]
  /// dS / d(elevation, extension, abduction, elbow flexion) per deg, and / d hand lateral per m.
  Eigen::Matrix<double, 5, 1> d_inputs = Eigen::Matrix<double, 5, 1>::Zero();
  /// dS / dq (per rad); zero when evaluated from angles alone.
  Eigen::Vector4d gradient = Eigen::Vector4d::Zero();
};

/// Centres of the abduction flag's two bands (deg): 0 (the arm in the sagittal plane) for
/// "not abducted", and (threshold + 90) / 2 for "abducted".
std::array<double, 2> rula_abduction_centres_deg(double threshold_deg) noexcept;

/// Centres of the hand's three bands (m of outward offset): across the midline, neutral, out
/// to the side. The neutral one is 0 (hand in line with its shoulder, forearm straight ahead:
/// the band is [-midline, side] but its posture-neutral point is the shoulder line); the
/// open ones lie halfway between their edge and the reach L1 + L2 (at least 5 % of the reach
/// beyond the edge, should the edge lie beyond the reach).
std::array<double, 3> rula_hand_centres_m(double midline_m, double side_threshold_m,
                                          double reach_m) noexcept;

/// The surrogate at posture q (rad), with the analytic gradient.
/// Errors: non-finite q, invalid options.
Result<RulaSurrogate> rula_surrogate(const UpperLimb4& model, const UpperLimb4::Joints& q,
                                     const RulaOptions& options = {});

/// The level function of the assessor's region Omega = {q : surrogate(q) <= tau}:
/// surrogate(q) - tau (RULA score units) at q (rad, the first 4 entries). NaN if the surrogate
/// fails (non-finite q or invalid options), which bake_level_region reports naming the node.
double rula_level(const UpperLimb4& model, const RulaOptions& options, double tau,
                  const JointVector& q) noexcept;

/// The surrogate from already mapped inputs, with d_inputs (gradient stays zero).
/// Errors: non-finite inputs, invalid options.
Result<RulaSurrogate> rula_surrogate(const RulaAngles& angles, const RulaOptions& options = {});

}  // namespace csef::fields
