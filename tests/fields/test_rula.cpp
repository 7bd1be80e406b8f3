// RULA on the 4-DoF upper limb and its differentiable surrogate: the tables against the text
// of docs/conventions.md section 4, band edges, worked cases computed by hand, the surrogate at
// every band centre, its monotonicity between centres, its gradient against central differences,
// and the assessor's optimum against a brute-force sampling.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/fields/numbers.hpp"
#include "csef/fields/rula_angles.hpp"
#include "csef/fields/rula_bands.hpp"
#include "csef/fields/rula_optimum.hpp"
#include "csef/fields/rula_options.hpp"
#include "csef/fields/rula_score.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/fields/rula_tables.hpp"

using namespace csef::fields;
using Joints = UpperLimb4::Joints;
using csef::fields::kPi;
constexpr double kRad = kPi / 180.0;

namespace {

// Degrees to a posture (q4 given as elbow flexion theta_e in deg, q4 = theta_e - 90).
Joints posture(double q1_deg, double q2_deg, double q3_deg, double elbow_deg) {
  return Joints(q1_deg * kRad, q2_deg * kRad, q3_deg * kRad, (elbow_deg - 90.0) * kRad);
}

RulaScore score(const UpperLimb4& m, const Joints& q, const RulaOptions& o = {}) {
  auto r = rula_score(m, q, o);
  REQUIRE(r.ok());
  return *r;
}

RulaSurrogate surrogate(const UpperLimb4& m, const Joints& q, const RulaOptions& o = {}) {
  auto r = rula_surrogate(m, q, o);
  REQUIRE(r.ok());
  return *r;
}

RulaSurrogate surrogate(const RulaAngles& a, const RulaOptions& o = {}) {
  auto r = rula_surrogate(a, o);
  REQUIRE(r.ok());
  return *r;
}

// The digits of a table as docs/conventions.md section 4 prints it, in reading order.
std::vector<int> digits(const std::string& text) {
  std::vector<int> d;
  for (char c : text)
    if (c >= '0' && c <= '9') d.push_back(c - '0');
  return d;
}

RulaAngles default_angles(const UpperLimb4& m) {
  auto a = rula_angles(m, Joints::Zero());
  REQUIRE(a.ok());
  return *a;
}

}  // namespace

TEST_CASE("rula tables: every entry as docs/conventions.md prints it") {
  // Table A with the "UAi:" and "LAj" labels stripped: for each UA, LA, wrist: twist 1, 2.
  const std::vector<int> a = digits(
      "12 22 23 33 22 22 33 33 23 33 33 44 "
      "23 33 34 44 33 33 34 44 34 44 44 55 "
      "33 44 44 55 34 44 44 55 44 44 45 55 "
      "44 44 45 55 44 44 45 55 44 45 55 66 "
      "55 55 56 67 56 66 67 77 66 67 77 78 "
      "77 77 78 89 88 88 89 99 99 99 99 99");
  REQUIRE(a.size() == 6u * 3u * 4u * 2u);
  std::size_t k = 0;
  for (int ua = 1; ua <= 6; ++ua)
    for (int la = 1; la <= 3; ++la)
      for (int w = 1; w <= 4; ++w)
        for (int t = 1; t <= 2; ++t) {
          INFO("A(" << ua << "," << la << "," << w << "," << t << ")");
          REQUIRE(rula_table_a(ua, la, w, t) == a[k++]);
        }
  const std::vector<int> b = digits(
      "13 23 34 55 66 77 / 23 23 45 55 67 77 / 33 34 45 56 67 77 / "
      "55 56 67 77 77 88 / 77 77 78 88 88 88 / 88 88 88 89 99 99");
  REQUIRE(b.size() == 72u);
  k = 0;
  for (int neck = 1; neck <= 6; ++neck)
    for (int trunk = 1; trunk <= 6; ++trunk)
      for (int legs = 1; legs <= 2; ++legs) {
        INFO("B(" << neck << "," << trunk << "," << legs << ")");
        REQUIRE(rula_table_b(neck, trunk, legs) == b[k++]);
      }
  const std::vector<int> c =
      digits("1233455 / 2234455 / 3334456 / 3334566 / 4445677 / 4456677 / 5566777 / 5567777");
  REQUIRE(c.size() == 56u);
  k = 0;
  for (int r = 1; r <= 8; ++r)
    for (int col = 1; col <= 7; ++col) REQUIRE(rula_table_c(r, col) == c[k++]);

  // the example of docs/conventions.md section 4, and the open rows/columns ("8+", "7+")
  // clamp.
  CHECK(rula_table_a(2, 1, 1, 1) == 2);
  CHECK(rula_table_c(11, 9) == 7);
  CHECK(rula_table_c(9, 1) == 5);
  CHECK(rula_table_a(7, 1, 1, 1) == 7);
}

TEST_CASE("rula tables: non-decreasing in every index (the surrogate's monotonicity needs it)") {
  for (int ua = 1; ua <= 6; ++ua)
    for (int la = 1; la <= 3; ++la)
      for (int w = 1; w <= 4; ++w)
        for (int t = 1; t <= 2; ++t) {
          const int v = rula_table_a(ua, la, w, t);
          if (ua < 6) CHECK(rula_table_a(ua + 1, la, w, t) >= v);
          if (la < 3) CHECK(rula_table_a(ua, la + 1, w, t) >= v);
          if (w < 4) CHECK(rula_table_a(ua, la, w + 1, t) >= v);
          if (t < 2) CHECK(rula_table_a(ua, la, w, t + 1) >= v);
        }
  for (int r = 1; r <= 8; ++r)
    for (int col = 1; col <= 7; ++col) {
      if (r < 8) CHECK(rula_table_c(r + 1, col) >= rula_table_c(r, col));
      if (col < 7) CHECK(rula_table_c(r, col + 1) >= rula_table_c(r, col));
    }
}

TEST_CASE("rula tables: smooth interpolation is exact at integers, C1 across cells") {
  for (int ua = 1; ua <= 6; ++ua)
    for (int la = 1; la <= 3; ++la) {
      const auto v = rula_table_a_smooth(ua, la, 2, 1);
      CHECK(v.value == rula_table_a(ua, la, 2, 1));
      CHECK(v.d_first == 0.0);
      CHECK(v.d_second == 0.0);
    }
  for (int r = 1; r <= 8; ++r)
    for (int col = 1; col <= 7; ++col)
      CHECK(rula_table_c_smooth(r, col).value == rula_table_c(r, col));
  // Replicated borders: beyond the table the value is the border's, flat.
  CHECK(rula_table_a_smooth(7.3, 1.0, 1, 1).value == 7.0);
  CHECK(rula_table_a_smooth(0.2, 1.0, 1, 1).value == 1.0);
  CHECK(rula_table_c_smooth(9.5, 7.5).value == 7.0);
  // Just either side of an integer line the derivative tends to zero (no kink).
  const auto lo = rula_table_a_smooth(3.0 - 1e-7, 1.6, 1, 1);
  const auto hi = rula_table_a_smooth(3.0 + 1e-7, 1.6, 1, 1);
  CHECK(std::abs(lo.d_first) < 1e-5);
  CHECK(std::abs(hi.d_first) < 1e-5);
  CHECK(std::abs(lo.value - hi.value) < 1e-6);
  // The composed grand table equals C(A + adj, column) at integer nodes.
  for (int ua = 1; ua <= 6; ++ua)
    for (int la = 1; la <= 3; ++la)
      CHECK(rula_grand_table_smooth(ua, la, 3, 2, 2, 4).value ==
            rula_table_c(rula_table_a(ua, la, 3, 2) + 2, 4));
}

TEST_CASE("rula bands: edges take the lower score") {
  CHECK(rula_upper_arm_flexion_band(0.0) == 1);
  CHECK(rula_upper_arm_flexion_band(20.0) == 1);
  CHECK(rula_upper_arm_flexion_band(20.0001) == 2);
  CHECK(rula_upper_arm_flexion_band(45.0) == 2);
  CHECK(rula_upper_arm_flexion_band(45.0001) == 3);
  CHECK(rula_upper_arm_flexion_band(90.0) == 3);
  CHECK(rula_upper_arm_flexion_band(90.0001) == 4);
  CHECK(rula_upper_arm_flexion_band(170.0) == 4);
  CHECK(rula_upper_arm_extension_band(20.0) == 1);
  CHECK(rula_upper_arm_extension_band(20.0001) == 2);
  CHECK(rula_lower_arm_band(59.9999) == 2);
  CHECK(rula_lower_arm_band(60.0) == 1);
  CHECK(rula_lower_arm_band(100.0) == 1);
  CHECK(rula_lower_arm_band(100.0001) == 2);
  CHECK(rula_lower_arm_band(0.0) == 2);
}

TEST_CASE("rula angles: the mapping on named postures") {
  const UpperLimb4 m;  // H = 1.75 m
  SECTION("sagittal plane: elevation is flexion, extension is -q2") {
    auto a = rula_angles(m, posture(0, 30, 0, 80));
    REQUIRE(a.ok());
    CHECK(a->elevation_deg == Approx(30.0).margin(1e-12));
    CHECK(a->extension_deg == 0.0);
    CHECK(a->abduction_deg == Approx(0.0).margin(1e-12));
    CHECK(a->elbow_flexion_deg == Approx(80.0).margin(1e-12));
    CHECK(a->flexion_deg() == Approx(30.0).margin(1e-12));
    a = rula_angles(m, posture(0, -40, 0, 80));
    REQUIRE(a.ok());
    CHECK(a->elevation_deg == Approx(0.0).margin(1e-12));
    CHECK(a->extension_deg == Approx(40.0).margin(1e-12));
    CHECK(a->flexion_deg() == Approx(-40.0).margin(1e-12));
  }
  SECTION("pure abduction: elevation and abduction equal q1") {
    auto a = rula_angles(m, posture(60, 0, 0, 90));
    REQUIRE(a.ok());
    CHECK(a->elevation_deg == Approx(60.0).margin(1e-12));
    CHECK(a->abduction_deg == Approx(60.0).margin(1e-12));
    CHECK(a->extension_deg == 0.0);
  }
  SECTION("arm raised forward: q1 turns about the arm and changes nothing") {
    auto a = rula_angles(m, posture(50, 90, 0, 90));
    REQUIRE(a.ok());
    CHECK(a->elevation_deg == Approx(90.0).margin(1e-12));
    CHECK(a->abduction_deg == Approx(0.0).margin(1e-12));
  }
  SECTION("behind the frontal plane: frontal elevation |q1| plus extension -q2") {
    auto a = rula_angles(m, posture(70, -30, 0, 90));
    REQUIRE(a.ok());
    CHECK(a->elevation_deg == Approx(70.0).margin(1e-12));
    CHECK(a->extension_deg == Approx(30.0).margin(1e-12));
  }
  SECTION("default thresholds scale with H = L1 / 0.186") {
    const RulaAngles a = default_angles(m);
    CHECK(a.midline_m == Approx(0.13 * 1.75));
    CHECK(a.side_threshold_m == Approx(0.05 * 1.75));
    CHECK(a.reach_m == Approx(0.386 * 1.75));
    CHECK(a.hand_lateral_m == Approx(0.0).margin(1e-15));
  }
}

TEST_CASE("rula score: the documented worked case and the adjustments") {
  const UpperLimb4 m;
  // Upper arm 30 deg flexion, elbow 80 deg: upper arm 2, lower arm 1, A(2,1,1,1) = 2.
  RulaScore s = score(m, posture(0, 30, 0, 80));
  CHECK(s.upper_arm == 2);
  CHECK(s.lower_arm == 1);
  CHECK(s.score_a == 2);
  CHECK(s.score_b == 1);
  CHECK(s.score_c == 2);  // C(2, 1)

  // Internal rotation brings the hand L2 = 0.35 m medially, past the midline (0.2275 m): +1.
  s = score(m, posture(0, 0, 90, 90));
  CHECK(s.across_midline);
  CHECK_FALSE(s.out_to_side);
  CHECK(s.lower_arm == 2);
  // External rotation takes it 0.35 sin 60 = 0.30 m out, beyond 0.0875 m: +1.
  s = score(m, posture(0, 0, -60, 90));
  CHECK(s.out_to_side);
  CHECK(s.lower_arm == 2);
  // Hand within the neutral band either way: no adjustment.
  s = score(m, posture(0, 0, 20, 90));
  CHECK_FALSE(s.across_midline);
  CHECK_FALSE(s.out_to_side);
  CHECK(s.lower_arm == 1);

  // Abduction 40 deg: elevation band 2, +1 abducted = 3. 15 deg: not abducted, band 1.
  s = score(m, posture(40, 0, 0, 80));
  CHECK(s.abducted);
  CHECK(s.upper_arm_position == 2);
  CHECK(s.upper_arm == 3);
  s = score(m, posture(15, 0, 0, 80));
  CHECK_FALSE(s.abducted);
  CHECK(s.upper_arm == 1);

  // Band edges through the model: just either side of 45 deg of flexion.
  CHECK(score(m, posture(0, 44.999, 0, 80)).upper_arm == 2);
  CHECK(score(m, posture(0, 45.001, 0, 80)).upper_arm == 3);
  CHECK(score(m, posture(0, 90.001, 0, 80)).upper_arm == 4);
  CHECK(score(m, posture(0, -20.001, 0, 80)).upper_arm == 2);
  CHECK(score(m, posture(0, -19.999, 0, 80)).upper_arm == 1);
  CHECK(score(m, posture(0, 0, 0, 100.001)).lower_arm == 2);
  CHECK(score(m, posture(0, 0, 0, 99.999)).lower_arm == 1);
  CHECK(score(m, posture(0, 0, 0, 59.999)).lower_arm == 2);

  // Clamp of the upper arm to 1..6.
  RulaOptions o;
  o.arm_supported = true;
  CHECK(score(m, posture(0, 0, 0, 80), o).upper_arm == 1);
  o = {};
  o.shoulder_raised = true;
  // 130 deg forward elevation 4, raised +1 = 5; abducted too (q1 = 100 with q2 = -30):
  // frontal elevation 4, extension +1, abducted +1, raised +1 = 7 -> 6.
  CHECK(score(m, posture(0, 130, 0, 80), o).upper_arm == 5);
  const RulaScore big = score(m, posture(100, -30, 0, 80), o);
  CHECK(big.upper_arm_position == 5);
  CHECK(big.abducted);
  CHECK(big.upper_arm == 6);
}

TEST_CASE("rula score: full grand scores computed by hand from tables A, B, C") {
  const UpperLimb4 m;
  SECTION("60 deg flexion, elbow 120, wrist 2, muscle use; neck 3 trunk 2 legs 2, force 1") {
    RulaOptions o;
    o.wrist = 2;
    o.muscle_use_a = 1;
    o.neck = 3;
    o.trunk = 2;
    o.legs = 2;
    o.force_b = 1;
    const RulaScore s = score(m, posture(0, 60, 0, 120), o);
    CHECK(s.upper_arm == 3);       // 45-90 flexion
    CHECK(s.lower_arm == 2);       // > 100
    CHECK(s.score_a == 4);         // A(3,2,2,1): UA3 LA2 "34 44 .." -> 4
    CHECK(s.wrist_arm == 5);       // + muscle use
    CHECK(s.score_b == 4);         // B(3,2,2): "33 34 .." -> 4
    CHECK(s.neck_trunk_leg == 5);  // + force
    CHECK(s.score_c == 6);         // C(5,5): "4445677" -> 6
  }
  SECTION("100 deg flexion, shoulder raised, wrist 3 twist 2, force 2") {
    RulaOptions o;
    o.shoulder_raised = true;
    o.wrist = 3;
    o.wrist_twist = 2;
    o.force_a = 2;
    const RulaScore s = score(m, posture(0, 100, 0, 90), o);
    CHECK(s.upper_arm == 5);  // 4 + raised
    CHECK(s.lower_arm == 1);
    CHECK(s.score_a == 6);  // A(5,1,3,2): UA5 LA1 "55 55 56 .." -> 6
    CHECK(s.wrist_arm == 8);
    CHECK(s.score_c == 5);  // C(8,1)
  }
  SECTION("40 deg extension, arm supported; neck 5 trunk 4 legs 2 (column 8 -> 7+)") {
    RulaOptions o;
    o.arm_supported = true;
    o.neck = 5;
    o.trunk = 4;
    o.legs = 2;
    const RulaScore s = score(m, posture(0, -40, 0, 80), o);
    CHECK(s.upper_arm_position == 2);
    CHECK(s.upper_arm == 1);  // 2 - supported
    CHECK(s.score_a == 1);
    CHECK(s.score_b == 8);  // B(5,4,2): "77 77 78 88 .." -> 8
    CHECK(s.score_c == 5);  // C(1, 7+)
  }
}

TEST_CASE("rula: the left arm is the mirror image and scores the same") {
  const UpperLimb4 right(ArmSegments::from_height(1.75), Side::Right);
  const UpperLimb4 left(ArmSegments::from_height(1.75), Side::Left);
  std::mt19937 rng(11);
  const auto& lo = right.info().lower;
  const auto& hi = right.info().upper;
  for (int k = 0; k < 200; ++k) {
    Joints q;
    for (int i = 0; i < 4; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    CHECK(score(right, q).score_c == score(left, q).score_c);
    const RulaSurrogate r = surrogate(right, q), l = surrogate(left, q);
    CHECK(r.value == Approx(l.value).margin(1e-12));
    CHECK((r.gradient - l.gradient).norm() < 1e-9);
  }
}

TEST_CASE("rula surrogate: equals the discrete score at every combination of band centres") {
  const UpperLimb4 m;
  RulaAngles base = default_angles(m);
  const auto ac = rula_abduction_centres_deg(RulaOptions{}.abduction_threshold_deg);
  const auto hc = rula_hand_centres_m(base.midline_m, base.side_threshold_m, base.reach_m);
  std::vector<RulaOptions> variants(6);
  variants[1].shoulder_raised = true;
  variants[2].arm_supported = true;
  variants[3].wrist = 4;
  variants[3].wrist_twist = 2;
  variants[3].muscle_use_a = 1;
  variants[3].force_a = 3;
  variants[4].neck = 4;
  variants[4].trunk = 3;
  variants[4].legs = 2;
  variants[4].force_b = 2;
  variants[5].wrist = 2;
  variants[5].neck = 2;
  variants[5].muscle_use_b = 1;
  int checked = 0;
  for (const RulaOptions& o : variants)
    for (double e : kRulaUpperArmFlexionCentresDeg)
      for (double x : kRulaUpperArmExtensionCentresDeg)
        for (double ab : ac)
          for (double el : kRulaLowerArmCentresDeg)
            for (double h : hc) {
              RulaAngles a = base;
              a.elevation_deg = e;
              a.extension_deg = x;
              a.abduction_deg = ab;
              a.elbow_flexion_deg = el;
              a.hand_lateral_m = h;
              auto d = rula_score(a, o);
              REQUIRE(d.ok());
              const RulaSurrogate s = surrogate(a, o);
              INFO("elev " << e << " ext " << x << " abd " << ab << " elbow " << el << " hand "
                           << h);
              REQUIRE(s.value == Approx(d->score_c).margin(1e-12));
              REQUIRE(s.upper_arm == Approx(d->upper_arm_position + (d->abducted ? 1 : 0) +
                                            (o.shoulder_raised ? 1 : 0) - (o.arm_supported ? 1 : 0))
                                         .margin(1e-12));
              REQUIRE(s.lower_arm == Approx(d->lower_arm).margin(1e-12));
              ++checked;
            }
  CHECK(checked == 6 * 144);

  // Through the model, at realisable centre postures (sagittal plane, hand straight ahead).
  for (double e : {0.0, 32.5, 67.5, 130.0})
    for (double el : kRulaLowerArmCentresDeg) {
      const Joints q = posture(0, e, 0, el);
      CHECK(surrogate(m, q).value == Approx(score(m, q).score_c).margin(1e-9));
    }
  const Joints ext = posture(0, -40, 0, 80);
  CHECK(surrogate(m, ext).value == Approx(score(m, ext).score_c).margin(1e-9));
}

TEST_CASE("rula surrogate: monotone between adjacent band centres") {
  const UpperLimb4 m;
  const RulaAngles base = default_angles(m);
  const auto ac = rula_abduction_centres_deg(20.0);
  const auto hc = rula_hand_centres_m(base.midline_m, base.side_threshold_m, base.reach_m);
  // For each input: its centres in order and the direction of the score between them.
  struct Part {
    int input;
    std::vector<double> centres;
  };
  const std::vector<Part> parts = {
      {0, {kRulaUpperArmFlexionCentresDeg.begin(), kRulaUpperArmFlexionCentresDeg.end()}},
      {1, {kRulaUpperArmExtensionCentresDeg.begin(), kRulaUpperArmExtensionCentresDeg.end()}},
      {2, {ac.begin(), ac.end()}},
      {3, {kRulaLowerArmCentresDeg.begin(), kRulaLowerArmCentresDeg.end()}},
      {4, {hc.begin(), hc.end()}}};
  auto set = [](RulaAngles& a, int input, double v) {
    double* f[5] = {&a.elevation_deg, &a.extension_deg, &a.abduction_deg, &a.elbow_flexion_deg,
                    &a.hand_lateral_m};
    *f[input] = v;
  };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  RulaOptions o;
  o.wrist = 2;  // a less saturated column of table A
  for (int trial = 0; trial < 200; ++trial) {
    // The other inputs anywhere (not only at centres).
    RulaAngles a = base;
    a.elevation_deg = 150.0 * u01(rng);
    a.extension_deg = 60.0 * u01(rng);
    a.abduction_deg = -10.0 + 100.0 * u01(rng);
    a.elbow_flexion_deg = 150.0 * u01(rng);
    a.hand_lateral_m = -0.6 + 1.2 * u01(rng);
    for (const Part& p : parts)
      for (std::size_t c = 0; c + 1 < p.centres.size(); ++c) {
        RulaAngles x = a;
        set(x, p.input, p.centres[c]);
        RulaAngles y = a;
        set(y, p.input, p.centres[c + 1]);
        const double s0 = surrogate(x, o).value, s1 = surrogate(y, o).value;
        const double dir = s1 >= s0 ? 1.0 : -1.0;
        double prev = s0;
        for (int k = 1; k <= 64; ++k) {
          RulaAngles z = a;
          set(z, p.input, p.centres[c] + (p.centres[c + 1] - p.centres[c]) * k / 64.0);
          const double v = surrogate(z, o).value;
          INFO("input " << p.input << " between centres " << c << " and " << c + 1);
          REQUIRE(dir * (v - prev) >= -1e-12);
          prev = v;
        }
      }
  }
  // Through the model: raising the arm forward never lowers the surrogate.
  double prev = 0.0;
  for (int k = 0; k <= 340; ++k) {
    const double v = surrogate(m, posture(0, 0.5 * k, 0, 80)).value;
    REQUIRE(v >= prev - 1e-12);
    prev = v;
  }
}

TEST_CASE("rula angles and surrogate: analytic derivatives against central differences") {
  const UpperLimb4 m;
  std::mt19937 rng(2024);
  const auto& lo = m.info().lower;
  const auto& hi = m.info().upper;
  std::vector<RulaOptions> variants(3);
  variants[1].wrist = 3;
  variants[1].neck = 2;
  variants[1].trunk = 2;
  variants[2].shoulder_raised = true;
  variants[2].force_a = 1;
  int tested = 0;
  for (int k = 0; k < 600; ++k) {
    Joints q;
    for (int i = 0; i < 4; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    // Away from the mapping's non-differentiable sets: hanging down, the frontal plane
    // (max(u_f, 0)), the arm straight sideways.
    const double uf = std::sin(q[1]), ul = std::sin(q[0]) * std::cos(q[1]);
    const double ud = std::cos(q[0]) * std::cos(q[1]);
    if (std::abs(uf) < 1e-3 || std::hypot(uf, ul) < 1e-3 || std::hypot(uf, ud) < 1e-3) continue;
    const RulaOptions& o = variants[static_cast<std::size_t>(k) % variants.size()];
    RulaAnglesJacobian jac;
    REQUIRE(rula_angles(m, q, o, &jac).ok());
    const RulaSurrogate s = surrogate(m, q, o);
    const double h = 1e-6;
    for (int i = 0; i < 4; ++i) {
      Joints qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const RulaAngles ap = *rula_angles(m, qp, o), am = *rula_angles(m, qm, o);
      const double fd[5] = {(ap.elevation_deg - am.elevation_deg) / (2 * h),
                            (ap.extension_deg - am.extension_deg) / (2 * h),
                            (ap.abduction_deg - am.abduction_deg) / (2 * h),
                            (ap.elbow_flexion_deg - am.elbow_flexion_deg) / (2 * h),
                            (ap.hand_lateral_m - am.hand_lateral_m) / (2 * h)};
      for (int r = 0; r < 5; ++r) {
        INFO("q = " << q.transpose() << ", d input " << r << " / d q" << i + 1);
        REQUIRE(jac(r, i) == Approx(fd[r]).margin(1e-5).epsilon(1e-6));
      }
      const double fds = (surrogate(m, qp, o).value - surrogate(m, qm, o).value) / (2 * h);
      INFO("q = " << q.transpose() << ", dS/dq" << i + 1);
      REQUIRE(s.gradient[i] == Approx(fds).margin(2e-6).epsilon(1e-5));
    }
    ++tested;
  }
  CHECK(tested > 500);
}

TEST_CASE("assessor_optimum: inside the limits, minimal against brute force") {
  const UpperLimb4 m;  // default subject, H = 1.75 m, the paper's limits
  const JointVector& lo = m.info().lower;
  const JointVector& hi = m.info().upper;
  auto qo = assessor_optimum(m, lo, hi);
  REQUIRE(qo.ok());
  const Joints q = *qo;
  for (int i = 0; i < 4; ++i) {
    CHECK(q[i] >= lo[i]);
    CHECK(q[i] <= hi[i]);
  }
  const double best = surrogate(m, q).value;
  // The construction's minimiser: arm hanging in the sagittal plane, hand straight ahead,
  // elbow at the centre of RULA's 60-100 band (80 deg, q4 = -pi/18).
  CHECK(best == Approx(1.0).margin(1e-12));
  CHECK(std::abs(q[0]) < 1e-3);
  CHECK(std::abs(q[1]) < 1e-3);
  CHECK(std::abs(q[2]) < 1e-3);
  CHECK(q[3] == Approx(-kPi / 18.0).margin(1e-3));
  CHECK(score(m, q).score_c == 1);

  // Dense brute force: a 21^4 grid and random samples never beat it.
  const int n = 21;
  double brute = HUGE_VAL;
  Joints p;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c)
        for (int d = 0; d < n; ++d) {
          const int ix[4] = {a, b, c, d};
          for (int i = 0; i < 4; ++i) p[i] = lo[i] + (hi[i] - lo[i]) * ix[i] / (n - 1.0);
          brute = std::min(brute, surrogate(m, p).value);
        }
  std::mt19937 rng(99);
  for (int k = 0; k < 20000; ++k) {
    for (int i = 0; i < 4; ++i) p[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    brute = std::min(brute, surrogate(m, p).value);
  }
  CHECK(best <= brute + 1e-12);
}

TEST_CASE("assessor_optimum: restricted limits, saturated tables and ties") {
  const UpperLimb4 m;
  SECTION("limits that exclude the neutral elbow: the optimum sits on the bound") {
    JointVector lo = m.info().lower, hi = m.info().upper;
    hi[3] = -40.0 * kRad;  // elbow at most 50 deg of flexion
    lo[1] = 10.0 * kRad;   // at least 10 deg of flexion
    auto qo = assessor_optimum(m, lo, hi);
    REQUIRE(qo.ok());
    CHECK((*qo)[3] == Approx(hi[3]).margin(1e-6));
    CHECK((*qo)[1] == Approx(lo[1]).margin(1e-6));
    // Brute force within these limits.
    const double best = surrogate(m, Joints(*qo)).value;
    std::mt19937 rng(3);
    Joints p;
    for (int k = 0; k < 30000; ++k) {
      for (int i = 0; i < 4; ++i) p[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
      REQUIRE(best <= surrogate(m, p).value + 1e-12);
    }
  }
  SECTION("a saturated table C column makes a plateau: ties go to the neutral posture") {
    RulaOptions o;
    o.neck = 6;
    o.trunk = 6;  // B = 9 -> column 7+, where C(1, 7) = C(2, 7) = 5
    auto qo = assessor_optimum(m, m.info().lower, m.info().upper, o);
    REQUIRE(qo.ok());
    CHECK(surrogate(m, Joints(*qo), o).value == Approx(5.0).margin(1e-12));
    CHECK(Joints(*qo).norm() < 1e-6);  // q = 0 lies on the plateau
    // The plateau is U = 1 (any L) or L = 1 (U <= 2): another neutral with the arm hanging
    // lies on it too, and the answer moves to it.
    RulaOptimumSearch search;
    search.neutral = posture(0, 0, 10, 110);
    auto q2 = assessor_optimum(m, m.info().lower, m.info().upper, o, search);
    REQUIRE(q2.ok());
    CHECK((Joints(*q2) - search.neutral).norm() < 1e-6);
  }
}

TEST_CASE("rula: errors are reported, not thrown") {
  const UpperLimb4 m;
  Joints bad = Joints::Zero();
  bad[2] = std::nan("");
  CHECK_FALSE(rula_score(m, bad).ok());
  CHECK_FALSE(rula_surrogate(m, bad).ok());
  RulaOptions o;
  o.wrist = 5;
  auto r = rula_score(m, Joints::Zero(), o);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().find("wrist") != std::string::npos);
  o = {};
  o.abduction_threshold_deg = 95.0;
  CHECK_FALSE(rula_surrogate(m, Joints::Zero(), o).ok());
  JointVector lo = m.info().lower, hi = m.info().upper;
  CHECK_FALSE(assessor_optimum(m, lo.head(3), hi).ok());
  std::swap(lo[0], hi[0]);
  CHECK_FALSE(assessor_optimum(m, lo, hi).ok());
  RulaOptimumSearch s;
  s.samples_per_axis = 1;
  CHECK_FALSE(assessor_optimum(m, m.info().lower, m.info().upper, {}, s).ok());
}
