#include "csef/fields/rula_tables.hpp"

#include <algorithm>
#include <cmath>

namespace csef::fields {
namespace {

// Table A of McAtamney and Corlett (1993) as docs/conventions.md section 4 prints it:
// [upper arm][lower arm][wrist][twist].
constexpr int kTableA[6][3][4][2] = {
    {{{1, 2}, {2, 2}, {2, 3}, {3, 3}},
     {{2, 2}, {2, 2}, {3, 3}, {3, 3}},
     {{2, 3}, {3, 3}, {3, 3}, {4, 4}}},
    {{{2, 3}, {3, 3}, {3, 4}, {4, 4}},
     {{3, 3}, {3, 3}, {3, 4}, {4, 4}},
     {{3, 4}, {4, 4}, {4, 4}, {5, 5}}},
    {{{3, 3}, {4, 4}, {4, 4}, {5, 5}},
     {{3, 4}, {4, 4}, {4, 4}, {5, 5}},
     {{4, 4}, {4, 4}, {4, 5}, {5, 5}}},
    {{{4, 4}, {4, 4}, {4, 5}, {5, 5}},
     {{4, 4}, {4, 4}, {4, 5}, {5, 5}},
     {{4, 4}, {4, 5}, {5, 5}, {6, 6}}},
    {{{5, 5}, {5, 5}, {5, 6}, {6, 7}},
     {{5, 6}, {6, 6}, {6, 7}, {7, 7}},
     {{6, 6}, {6, 7}, {7, 7}, {7, 8}}},
    {{{7, 7}, {7, 7}, {7, 8}, {8, 9}},
     {{8, 8}, {8, 8}, {8, 9}, {9, 9}},
     {{9, 9}, {9, 9}, {9, 9}, {9, 9}}},
};

// Table B: [neck][trunk][legs].
constexpr int kTableB[6][6][2] = {
    {{1, 3}, {2, 3}, {3, 4}, {5, 5}, {6, 6}, {7, 7}},
    {{2, 3}, {2, 3}, {4, 5}, {5, 5}, {6, 7}, {7, 7}},
    {{3, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 7}, {7, 7}},
    {{5, 5}, {5, 6}, {6, 7}, {7, 7}, {7, 7}, {8, 8}},
    {{7, 7}, {7, 7}, {7, 8}, {8, 8}, {8, 8}, {8, 8}},
    {{8, 8}, {8, 8}, {8, 8}, {8, 9}, {9, 9}, {9, 9}},
};

// Table C: [wrist/arm score 1-8+][neck/trunk/leg score 1-7+].
constexpr int kTableC[8][7] = {
    {1, 2, 3, 3, 4, 5, 5}, {2, 2, 3, 4, 4, 5, 5}, {3, 3, 3, 4, 4, 5, 6}, {3, 3, 3, 4, 5, 6, 6},
    {4, 4, 4, 5, 6, 7, 7}, {4, 4, 5, 6, 6, 7, 7}, {5, 5, 6, 6, 7, 7, 7}, {5, 5, 6, 7, 7, 7, 7},
};

// Zero-based index of a one-based score clamped to 1..n.
int idx(int score, int n) noexcept { return std::clamp(score, 1, n) - 1; }

// One axis of the smoothed interpolation: the two zero-based neighbours (clamped, so the
// border is replicated), the smoothstep weight of the upper one and its derivative.
struct Axis {
  int lo = 0;
  int hi = 0;
  double w = 0.0;
  double dw = 0.0;
};

Axis axis(double x, int n) noexcept {
  Axis a;
  if (!(x > 1.0)) return a;  // at or below the first entry (NaN lands here too)
  if (x >= static_cast<double>(n)) {
    a.lo = a.hi = n - 1;
    return a;
  }
  const double f = std::floor(x);
  const double t = x - f;
  a.lo = static_cast<int>(f) - 1;
  a.hi = a.lo + 1;
  a.w = t * t * (3.0 - 2.0 * t);
  a.dw = 6.0 * t * (1.0 - t);
  return a;
}

template <class Lookup>
RulaTableValue bilinear(const Axis& a, const Axis& b, Lookup at) noexcept {
  const double v00 = at(a.lo, b.lo), v01 = at(a.lo, b.hi);
  const double v10 = at(a.hi, b.lo), v11 = at(a.hi, b.hi);
  const double lo = v00 + b.w * (v01 - v00);
  const double hi = v10 + b.w * (v11 - v10);
  RulaTableValue r;
  r.value = lo + a.w * (hi - lo);
  r.d_first = a.dw * (hi - lo);
  r.d_second = b.dw * ((1.0 - a.w) * (v01 - v00) + a.w * (v11 - v10));
  return r;
}

}  // namespace

int rula_table_a(int upper_arm, int lower_arm, int wrist, int twist) noexcept {
  return kTableA[idx(upper_arm, 6)][idx(lower_arm, 3)][idx(wrist, 4)][idx(twist, 2)];
}

int rula_table_b(int neck, int trunk, int legs) noexcept {
  return kTableB[idx(neck, 6)][idx(trunk, 6)][idx(legs, 2)];
}

int rula_table_c(int wrist_arm, int neck_trunk_leg) noexcept {
  return kTableC[idx(wrist_arm, 8)][idx(neck_trunk_leg, 7)];
}

RulaTableValue rula_table_a_smooth(double upper_arm, double lower_arm, int wrist,
                                   int twist) noexcept {
  const int w = idx(wrist, 4), t = idx(twist, 2);
  return bilinear(axis(upper_arm, 6), axis(lower_arm, 3),
                  [&](int i, int j) { return static_cast<double>(kTableA[i][j][w][t]); });
}

RulaTableValue rula_table_c_smooth(double wrist_arm, double neck_trunk_leg) noexcept {
  return bilinear(axis(wrist_arm, 8), axis(neck_trunk_leg, 7),
                  [](int i, int j) { return static_cast<double>(kTableC[i][j]); });
}

RulaTableValue rula_grand_table_smooth(double upper_arm, double lower_arm, int wrist, int twist,
                                       int adjust_a, int neck_trunk_leg) noexcept {
  const int w = idx(wrist, 4), t = idx(twist, 2), col = idx(neck_trunk_leg, 7);
  return bilinear(axis(upper_arm, 6), axis(lower_arm, 3), [&](int i, int j) {
    return static_cast<double>(kTableC[idx(kTableA[i][j][w][t] + adjust_a, 8)][col]);
  });
}

}  // namespace csef::fields
