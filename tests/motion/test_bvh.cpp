// The BVH reader (bvh.hpp): synthetic files of known postures come back as the model's q
// whatever the file's conventions (Euler orders, position channels, a turned rest pose, the
// body turning under the arms), and every kind of broken file is refused with one line.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "csef/motion/bvh.hpp"
#include "csef/motion/model_joints.hpp"
#include "synthetic_bvh.hpp"

namespace {
using Catch::Matchers::Contains;
using csef::fields::Side;
using csef::fields::UpperLimb4;
constexpr double kBvhPi = 3.14159265358979323846;

std::vector<Eigen::Vector4d> bvh_random_postures(const UpperLimb4& arm, std::size_t n,
                                                 unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector4d> qs(n);
  for (Eigen::Vector4d& q : qs)
    for (int j = 0; j < 4; ++j) {
      // Elbow flexion of at least 15 deg: a straighter elbow leaves the axial rotation open
      // (tested on its own below).
      const double lo = j == 3 ? std::max(arm.info().lower[3], 0.27 - kBvhPi / 2) : arm.info().lower[j];
      q[j] = std::uniform_real_distribution<double>(lo, arm.info().upper[j])(rng);
    }
  return qs;
}

// The worst |q - truth| over the track, scaled by |cos q2| as in test_model_joints.cpp (the
// sequence's own loss of precision near its gimbal lock); within 0.057 deg of the lock, where
// the mapping keeps the rotation to 1e-6 rad but not the split of q1 and q3, the rotation's
// error divided by 1e6 (so the bound below says 1e-6 rad there).
double bvh_worst(const csef::motion::ModelTrack& t, const std::vector<Eigen::Vector4d>& truth) {
  double worst = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double c = std::abs(std::cos(truth[i][1]));
    if (c < 1e-3)
      worst = std::max(worst, 1e-6 * (UpperLimb4::shoulder_rotation(t.q[i]) -
                                      UpperLimb4::shoulder_rotation(truth[i])).cwiseAbs().maxCoeff());
    else
      worst = std::max(worst, (t.q[i] - truth[i]).cwiseAbs().maxCoeff() * c);
  }
  return worst;
}

Eigen::Matrix3d bvh_turn(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitY())).toRotationMatrix();
}
}  // namespace

TEST_CASE("bvh: known postures of both arms come back under every file convention", "[motion][bvh]") {
  const UpperLimb4 right(csef::fields::ArmSegments::from_height(1.75), Side::Right);
  const UpperLimb4 left(csef::fields::ArmSegments::from_height(1.75), Side::Left);
  const auto qr = bvh_random_postures(right, 300, 11);
  const auto ql = bvh_random_postures(left, 300, 12);
  struct Case {
    const char* what;
    csef::test::SyntheticBvhStyle style;
  };
  std::vector<Case> cases(5);
  cases[0].what = "ZXY, Y up";
  cases[1].what = "every Euler order, one per joint";
  cases[1].style.orders = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  cases[2].what = "position channels on every joint";
  cases[2].style.positions_everywhere = true;
  cases[2].style.orders = {"XYZ", "ZYX"};
  cases[3].what = "a Z-up file";
  cases[3].style.world = Eigen::AngleAxisd(kBvhPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  cases[3].style.orders = {"ZYX", "YXZ"};
  cases[4].what = "a rest pose turned anyhow and Xsens-style names";
  cases[4].style.world = bvh_turn(0.3, -1.1, 2.0);
  cases[4].style.names = {"RightUpperArm", "RightForeArm", "RightHand",
                          "LeftUpperArm", "LeftForeArm", "LeftHand"};
  cases[4].style.seed = 5;
  for (const Case& c : cases) {
    INFO(c.what);
    const std::string text = csef::test::synthetic_bvh(qr, ql, 32.55, 35.0, c.style);
    auto rec = csef::motion::read_bvh(text, "synthetic.bvh");
    REQUIRE(rec);
    REQUIRE(rec->frame_count() == qr.size());
    REQUIRE(rec->arms.size() == 2);
    CHECK(rec->time_s[1] == Approx(0.01).margin(1e-15));
    auto mr = csef::motion::model_joints(*rec->arm(Side::Right), right);
    auto ml = csef::motion::model_joints(*rec->arm(Side::Left), left);
    REQUIRE(mr);
    REQUIRE(ml);
    CHECK(bvh_worst(*mr, qr) < 1e-12);
    CHECK(bvh_worst(*ml, ql) < 1e-12);
  }
}

TEST_CASE("bvh: named postures in closed form", "[motion][bvh]") {
  // Arm forward at 90 deg flexion with the elbow flexed 90 deg (forearm up), arm straight out
  // to the side, and arm down with the forearm swung across the body.
  const std::vector<Eigen::Vector4d> q = {{0, kBvhPi / 2 - 0.2, 0, 0}, {kBvhPi / 2, 0, 0, -0.5}, {0, 0, kBvhPi / 3, 0}};
  const std::string text = csef::test::synthetic_bvh(q, q, 30, 30);
  auto rec = csef::motion::read_bvh(text, "named.bvh");
  REQUIRE(rec);
  for (Side side : {Side::Right, Side::Left}) {
    const csef::motion::ArmTrack& arm = *rec->arm(side);
    for (std::size_t i = 0; i < q.size(); ++i) {
      // theta_e = q4 + pi/2 and the upper arm's direction R_s e_z = -u in closed form.
      CHECK(arm.frames[i].elbow_flexion == Approx(q[i][3] + kBvhPi / 2).margin(1e-12));
      const Eigen::Vector3d u = -arm.frames[i].rotation.col(2);
      const Eigen::Vector3d expected(std::sin(q[i][1]), -std::sin(q[i][0]) * std::cos(q[i][1]),
                                     -std::cos(q[i][0]) * std::cos(q[i][1]));
      CHECK((u - expected).norm() < 1e-12);
    }
  }
}

TEST_CASE("bvh: a straight elbow leaves the axial rotation open", "[motion][bvh]") {
  const std::vector<Eigen::Vector4d> q = {{0.2, 0.3, 0.4, -0.4}, {0.2, 0.35, 0.1, -kBvhPi / 2}, {0.2, 0.3, 0.4, -1.45}};
  auto rec = csef::motion::read_bvh(csef::test::synthetic_bvh(q, q, 30, 30), "straight.bvh");
  REQUIRE(rec);
  const auto& frames = rec->arm(Side::Right)->frames;
  CHECK(frames[0].axial_defined);
  CHECK_FALSE(frames[1].axial_defined);  // 0 deg of flexion
  CHECK_FALSE(frames[2].axial_defined);  // 6.9 deg, under the 10 deg bound
  auto m = csef::motion::model_joints(*rec->arm(Side::Right), UpperLimb4());
  REQUIRE(m);
  CHECK(m->axial_held[1] == 1);
  CHECK(m->q[1][2] == Approx(0.4).margin(1e-12));
  CHECK(m->q[1][1] == Approx(0.35).margin(1e-12));
  CHECK(m->q[1][3] == Approx(-kBvhPi / 2).margin(1e-7));
}

TEST_CASE("bvh: broken files are refused with one line naming what is wrong", "[motion][bvh]") {
  const std::vector<Eigen::Vector4d> q(3, Eigen::Vector4d(0.2, 0.3, 0.1, -0.2));
  const std::string good = csef::test::synthetic_bvh(q, q, 30, 30);
  auto error_of = [](const std::string& text, const csef::motion::BvhJointNames& names = {}) {
    auto r = csef::motion::read_bvh(text, "f.bvh", names);
    REQUIRE_FALSE(r);
    CHECK(r.error().find('\n') == std::string::npos);
    return r.error();
  };
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    const std::size_t p = s.find(from);
    REQUIRE(p != std::string::npos);
    return s.replace(p, from.size(), to);
  };
  const std::size_t motion = good.find("MOTION");
  const std::size_t last_line = good.rfind('\n', good.size() - 2);
  CHECK(error_of("") == "f.bvh: does not start with HIERARCHY (not a BVH file)");
  CHECK(error_of("time\tr_shoulder_elev\n0 1\n") ==
        "f.bvh: does not start with HIERARCHY (not a BVH file)");
  CHECK(error_of(good.substr(0, motion)) ==
        "f.bvh: no MOTION section (the file ends in the hierarchy)");
  CHECK(error_of(good.substr(0, good.find("JOINT Neck") + 10)) ==
        "f.bvh: the file ends in the hierarchy (expected '{')");
  // Truncated frames, a short line, a long line, more lines, a NaN.
  CHECK(error_of(good.substr(0, last_line + 1)) ==
        "f.bvh: Frames: 3, but the file ends after 2 frame lines (truncated)");
  CHECK_THAT(error_of(good + "0 0 0\n"), Contains("more frame lines than Frames: 3"));
  const std::string body = good.substr(0, good.size() - 1);  // without the last newline
  CHECK_THAT(error_of(body.substr(0, body.rfind(' ')) + "\n"),
             Contains("41 values, the hierarchy has 42 channels"));
  CHECK_THAT(error_of(body + " 7\n"), Contains("43 values, the hierarchy has 42 channels"));
  CHECK_THAT(error_of(body.substr(0, body.rfind(' ')) + " nan\n"), Contains("value 42 'nan' is not a finite number"));
  CHECK(error_of(replace(good, "Frames: 3", "Frames: 1000000000000")) ==
        "f.bvh: Frames '1000000000000': more than 10000000 frames");
  CHECK_THAT(error_of(replace(good, "Frames: 3", "Frames: 9000000")), Contains("cannot fit in"));
  CHECK(error_of(replace(good, "Frames: 3", "Frames: -2")) == "f.bvh: Frames '-2' is not a frame count");
  CHECK(error_of(replace(good, "Frames: 3", "Frames: 0")) == "f.bvh: Frames: 0 (no motion to assess)");
  CHECK(error_of(replace(good, "Frame Time: 0.01", "Frame Time: 0")) ==
        "f.bvh: Frame Time '0' is not a positive number of seconds");
  CHECK_THAT(error_of(replace(good, "Xrotation", "Wrotation")), Contains("unknown channel 'Wrotation'"));
  CHECK_THAT(error_of(replace(good, "CHANNELS 3", "CHANNELS 9")), Contains("a count of 0 to 6"));
  CHECK_THAT(error_of(replace(good, "OFFSET 0 10 0", "OFFSET 0 1e999 0")),
             Contains("'1e999' is not a finite number"));
  // Unbalanced braces: a missing '}' reads MOTION where a joint keyword belongs.
  CHECK_THAT(error_of(replace(good, "}\nMOTION", "MOTION")),
             Contains("expected JOINT, End Site or '}', found 'MOTION'"));
  // Unknown joints: the names tried, and an explicit name that is not there.
  CHECK(error_of(replace(good, "JOINT RightArm", "JOINT Humerus")) ==
        "f.bvh: no right upper arm joint (tried RightArm, RightUpperArm, RightUpArm, RUArm, rShldr, "
        "R_UpperArm, UpperArm_R, RightHumerus; the joint names can be given: right_upper_arm)");
  csef::motion::BvhJointNames names;
  names.left_hand = "LeftPalm";
  CHECK(error_of(good, names) == "f.bvh: no joint named 'LeftPalm' for the left hand");
  names.left_hand = "LeftShoulder";
  CHECK_THAT(error_of(good, names), Contains("are not a chain"));
  // The names given are used.
  auto renamed = csef::motion::read_bvh(replace(good, "JOINT RightArm", "JOINT Humerus"), "f.bvh",
                                        csef::motion::BvhJointNames{"Humerus", "", "", "", "", ""});
  REQUIRE(renamed);
  CHECK(renamed->arm(Side::Right)->source == "Humerus, RightForeArm, RightHand");
  // A zero-length upper arm.
  CHECK_THAT(error_of(replace(good, "OFFSET -30 0 0", "OFFSET 0 0 0")), Contains("the right arm's joints coincide"));
}
