// RULA's lookup tables A, B and C (McAtamney and Corlett, Applied Ergonomics 24(2), 1993),
// transcribed in docs/conventions.md section 4, and a C1, monotone interpolation of
// tables A and C for the differentiable surrogate (rula_surrogate.hpp).
#pragma once

namespace csef::fields {

/// Table A: posture score A (1-9) from upper arm (1-6), lower arm (1-3), wrist (1-4) and
/// wrist twist (1-2). Indices outside their range are clamped to it (RULA's "6+" etc.).
int rula_table_a(int upper_arm, int lower_arm, int wrist, int twist) noexcept;

/// Table B: posture score B (1-9) from neck (1-6), trunk (1-6) and legs (1-2); clamped.
int rula_table_b(int neck, int trunk, int legs) noexcept;

/// Table C: grand score (1-7) from the wrist/arm score (rows 1-8, "8+" clamps to 8) and the
/// neck/trunk/leg score (columns 1-7, "7+" clamps to 7); indices below 1 clamp to 1.
int rula_table_c(int wrist_arm, int neck_trunk_leg) noexcept;

/// A smoothly interpolated table value and its partial derivatives along the two
/// continuous indices (per unit of index).
struct RulaTableValue {
  double value = 0.0;
  double d_first = 0.0;   ///< d value / d first continuous index
  double d_second = 0.0;  ///< d value / d second continuous index
};

/// Table A at continuous upper-arm and lower-arm indices (wrist and twist stay integers).
/// Bilinear between the four surrounding entries, with each fractional index t passed
/// through smoothstep 3t^2 - 2t^3 first: exact at integer indices, C1 (the derivative is zero
/// on every integer line, so there is no kink across table cells), and non-decreasing in
/// each index because the table is. Outside 1..6 and 1..3 the border entries are
/// replicated, which clamps like the discrete table and stays C1.
RulaTableValue rula_table_a_smooth(double upper_arm, double lower_arm, int wrist,
                                   int twist) noexcept;

/// Table C at a continuous wrist/arm row and a continuous neck/trunk/leg column, built as
/// rula_table_a_smooth (rows replicated beyond 8, columns beyond 7).
RulaTableValue rula_table_c_smooth(double wrist_arm, double neck_trunk_leg) noexcept;

/// The grand score as one table over (upper arm 1-6, lower arm 1-3) for a fixed wrist,
/// twist, group-A adjustment (muscle use + force) and table-C column:
/// T(u, l) = C(A(u, l, wrist, twist) + adjust_a, neck_trunk_leg), interpolated as
/// rula_table_a_smooth. Composing the integer tables first and interpolating once keeps the
/// surrogate exact at integer parts and monotone (A and C are non-decreasing) while it
/// flattens only once at integer indices; interpolating A and then C would flatten twice
/// (S - 1 of order dq^8 instead of dq^4 around the optimum).
RulaTableValue rula_grand_table_smooth(double upper_arm, double lower_arm, int wrist, int twist,
                                       int adjust_a, int neck_trunk_leg) noexcept;

}  // namespace csef::fields
