// Winter's anthropometric segment data: the one table every model, assessor and simulation
// reads (docs/conventions.md, section 3, "Anthropometry").
//
// Source: D. A. Winter, "Biomechanics and Motor Control of Human Movement", Wiley, chapter 4
// (Anthropometry): figure 4.1 (segment lengths as fractions of body height H) and table 4.1
// (segment mass / body mass, centre of mass from the proximal end / segment length, radius
// of gyration about the centre of mass / segment length).
#pragma once

namespace csef::fields::anthropometry {

/// One segment's fractions.
struct SegmentFractions {
  double length;    ///< segment length / body height H (figure 4.1)
  double mass;      ///< segment mass / body mass (table 4.1)
  double com;       ///< centre of mass from the proximal end / segment length (table 4.1)
  double gyration;  ///< radius of gyration about the centre of mass / segment length (table 4.1)
};

/// Shoulder (glenohumeral axis) to elbow.
inline constexpr SegmentFractions kUpperArm{0.186, 0.028, 0.436, 0.322};
/// Elbow to wrist.
inline constexpr SegmentFractions kForearm{0.146, 0.016, 0.430, 0.303};
/// Wrist to fingertip.
inline constexpr SegmentFractions kHand{0.108, 0.006, 0.506, 0.297};

/// Elbow to the grasp point, taken at mid-hand: 0.146 H + 0.108 H / 2 = 0.200 H (written out,
/// so that the length is the double 0.200 and not the sum's rounding).
inline constexpr double kGraspLength = 0.200;

/// Shoulder (biacromial) breadth / body height (figure 4.1: 0.259).
inline constexpr double kShoulderWidth = 0.259;
/// Shoulder centre to body midline / body height: half a biacromial breadth of about 0.26 H
/// (Winter's 0.259 rounded, as the RULA thresholds use it).
inline constexpr double kHalfShoulderWidth = 0.13;

}  // namespace csef::fields::anthropometry
