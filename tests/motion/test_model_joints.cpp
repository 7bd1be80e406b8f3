// The mapping from a recorded humerus orientation to the model's q (model_joints.hpp): back
// to the posture that made the rotation, on both arms, at the limits' edges, with the axial
// rotation held where the recording leaves it open.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "csef/motion/model_joints.hpp"

namespace {
using csef::fields::Side;
using csef::fields::UpperLimb4;
using csef::motion::ArmTrack;
using csef::motion::HumerusPose;
constexpr double kPi = 3.14159265358979323846;

HumerusPose pose_of(const UpperLimb4::Joints& q) {
  HumerusPose p;
  p.rotation = UpperLimb4::shoulder_rotation(q);
  p.elbow_flexion = q[3] + 0.5 * kPi;
  return p;
}

UpperLimb4::Joints random_within(const UpperLimb4& arm, std::mt19937_64& rng) {
  UpperLimb4::Joints q;
  for (int j = 0; j < 4; ++j)
    q[j] = std::uniform_real_distribution<double>(arm.info().lower[j], arm.info().upper[j])(rng);
  return q;
}
}  // namespace

TEST_CASE("model joints: every posture within the limits comes back from its rotation",
          "[motion]") {
  std::mt19937_64 rng(7);
  for (Side side : {Side::Right, Side::Left}) {
    const UpperLimb4 arm(csef::fields::ArmSegments::from_height(1.75), side);
    ArmTrack track;
    track.side = side;
    std::vector<UpperLimb4::Joints> truth;
    for (int i = 0; i < 2000; ++i) {
      truth.push_back(random_within(arm, rng));
      track.frames.push_back(pose_of(truth.back()));
    }
    // The limits' corners and the gimbal-free edges: q2 beyond pi/2 needs the second triple.
    // (1e-9 inside them: the round trip's last bit may fall either side of an edge).
    const double in = 1e-9;
    for (double q2 : {arm.info().lower[1] + in, 0.5 * kPi - 0.05, 0.5 * kPi + 0.05,
                      arm.info().upper[1] - in})
      for (double q1 : {arm.info().lower[0] + in, arm.info().upper[0] - in}) {
        truth.push_back({q1, q2, arm.info().upper[2] - in, arm.info().lower[3] + in});
        track.frames.push_back(pose_of(truth.back()));
      }
    auto mapped = csef::motion::model_joints(track, arm);
    REQUIRE(mapped);
    REQUIRE(mapped->q.size() == truth.size());
    // The sequence's angles lose precision as 1/|cos q2| near q2 = +-pi/2 (its gimbal lock):
    // the error scaled by |cos q2| is the rounding's. Within 0.057 deg of the lock the mapping
    // keeps the rotation (to 1e-6 rad) and not the split of q1 and q3.
    double worst = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const double c = std::abs(std::cos(truth[i][1]));
      if (c < 1e-3) {
        CHECK((UpperLimb4::shoulder_rotation(mapped->q[i]) - UpperLimb4::shoulder_rotation(truth[i]))
                  .cwiseAbs().maxCoeff() < 1e-6);
        CHECK(mapped->within_limits[i] == 1);
        continue;
      }
      worst = std::max(worst, (mapped->q[i] - truth[i]).cwiseAbs().maxCoeff() * c);
      CHECK(mapped->within_limits[i] == 1);
      CHECK(mapped->axial_held[i] == 0);
    }
    INFO("worst " << worst);
    CHECK(worst < 1e-14);
  }
}

TEST_CASE("model joints: the two triples of one rotation and the pick nearest the limits",
          "[motion]") {
  // q = (0, 120 deg, 0): the principal triple is (pi, 60 deg, pi), outside q1's limit.
  const UpperLimb4::Joints q(0.0, 2.0 * kPi / 3.0, 0.0, 0.0);
  const Eigen::Matrix3d r = UpperLimb4::shoulder_rotation(q);
  const Eigen::Vector3d p = csef::motion::principal_shoulder_angles(r);
  CHECK(std::abs(std::abs(p[0]) - kPi) < 1e-12);
  CHECK(p[1] == Approx(kPi / 3.0).margin(1e-12));
  CHECK(std::abs(std::abs(p[2]) - kPi) < 1e-12);
  const UpperLimb4 arm;
  const Eigen::Vector3d lo(arm.info().lower[0], arm.info().lower[1], arm.info().lower[2]);
  const Eigen::Vector3d hi(arm.info().upper[0], arm.info().upper[1], arm.info().upper[2]);
  const Eigen::Vector3d t = csef::motion::shoulder_angles_near(r, lo, hi, Eigen::Vector3d::Zero());
  CHECK((t - q.head<3>()).cwiseAbs().maxCoeff() < 1e-12);
  // Wide limits hold both triples: the previous frame's nearness decides.
  const Eigen::Vector3d wide(4.0, 4.0, 4.0);
  const Eigen::Vector3d a = csef::motion::shoulder_angles_near(r, -wide, wide, q.head<3>());
  CHECK((a - q.head<3>()).cwiseAbs().maxCoeff() < 1e-12);
  const Eigen::Vector3d other(-kPi, kPi / 3.0, kPi);
  const Eigen::Vector3d b = csef::motion::shoulder_angles_near(r, -wide, wide, other);
  CHECK((UpperLimb4::shoulder_rotation({b[0], b[1], b[2], 0.0}) - r).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((b - q.head<3>()).norm() > 1.0);
}

TEST_CASE("model joints: an open axial rotation is held from the nearest frame that fixes it",
          "[motion]") {
  const UpperLimb4 arm;
  ArmTrack track;
  const UpperLimb4::Joints a(0.3, 0.4, 0.5, -0.2), b(0.5, 0.6, -0.4, -0.1);
  HumerusPose open = pose_of(a);
  open.axial_defined = false;
  // An arbitrary turn about the upper arm: the first two columns say nothing.
  open.rotation = open.rotation * Eigen::AngleAxisd(2.9, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  track.frames = {open, pose_of(a), open, open, pose_of(b), open};
  auto m = csef::motion::model_joints(track, arm);
  REQUIRE(m);
  const std::vector<double> held = {a[2], a[2], a[2], a[2], b[2], b[2]};
  for (std::size_t i = 0; i < held.size(); ++i) {
    CHECK(m->q[i][2] == Approx(held[i]).margin(1e-12));
    // q1, q2 from the upper arm alone, whatever the open frames' turn about it.
    CHECK(m->q[i][0] == Approx(i == 4 ? b[0] : a[0]).margin(1e-12));
    CHECK(m->q[i][1] == Approx(i == 4 ? b[1] : a[1]).margin(1e-12));
    CHECK(m->axial_held[i] == (track.frames[i].axial_defined ? 0 : 1));
  }
  // Never fixed anywhere: q3 = 0.
  ArmTrack none;
  none.frames = {open, open};
  auto z = csef::motion::model_joints(none, arm);
  REQUIRE(z);
  CHECK(z->q[1][2] == 0.0);
}

TEST_CASE("model joints: a pose that is not a rotation and a side mismatch are refused",
          "[motion]") {
  const UpperLimb4 arm;
  ArmTrack track;
  HumerusPose bad;
  bad.rotation(0, 0) = 1.1;
  track.frames = {HumerusPose{}, bad};
  auto m = csef::motion::model_joints(track, arm);
  REQUIRE_FALSE(m);
  CHECK(m.error() == "frame 2 of the right arm: the humerus orientation is not a finite rotation");
  track.frames = {HumerusPose{}};
  track.side = Side::Left;
  auto s = csef::motion::model_joints(track, arm);
  REQUIRE_FALSE(s);
  CHECK(s.error() == "the recording's left arm cannot be mapped to a right arm model");
}

TEST_CASE("model joints: through the gimbal lock q1 and q3 stay continuous despite noise",
          "[motion]") {
  // q2 sweeps through 90 deg (the arm straight forward) with q1 and q3 fixed; each rotation is
  // disturbed by 1e-6 rad, as six-digit angles in a file disturb it. Far from the lock the
  // split of q1 and q3 is as good as the data (noise / cos q2); at it, the held q1 keeps it.
  const UpperLimb4 arm;
  const double q1 = 0.35, q3 = 0.09;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-6);
  ArmTrack track;
  std::vector<UpperLimb4::Joints> truth;
  for (int i = 0; i <= 400; ++i) {
    truth.push_back({q1, 1.2 + 0.7 * i / 400.0, q3, -0.5});
    HumerusPose p = pose_of(truth.back());
    const Eigen::Vector3d w(noise(rng), noise(rng), noise(rng));
    p.rotation = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * p.rotation;
    track.frames.push_back(p);
  }
  auto m = csef::motion::model_joints(track, arm);
  REQUIRE(m);
  double worst = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    worst = std::max(worst, (m->q[i] - truth[i]).cwiseAbs().maxCoeff());
    CHECK(m->within_limits[i] == 1);
    // The pose itself is kept: R_s of the mapped q is the given rotation to within the noise
    // (and, at the lock, cos q2 times the held q1's error).
    CHECK((UpperLimb4::shoulder_rotation(m->q[i]) - track.frames[i].rotation).cwiseAbs().maxCoeff() < 1e-5);
  }
  INFO("worst " << worst);
  CHECK(worst < 2e-3);
}
