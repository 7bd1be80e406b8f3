#include "csef/motion/model_joints.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "csef/fields/model_limits.hpp"
#include "csef/fields/numbers.hpp"

namespace csef::motion {
namespace {
using fields::kPi;

// How far x lies outside [lo, hi] (0 inside).
double outside(double x, double lo, double hi) noexcept {
  return x < lo ? lo - x : (x > hi ? x - hi : 0.0);
}

// x + 2 pi k for the k that brings x nearest [lo, hi] (into it when its span allows); of two
// equally near (a box wider than a turn), the one nearest `previous`.
double wrap_near(double x, double lo, double hi, double previous) noexcept {
  const double k = std::round((0.5 * (lo + hi) - x) / (2.0 * kPi));
  double best = x + 2.0 * kPi * k;
  for (double d : {-2.0 * kPi, 2.0 * kPi}) {
    const double c = x + 2.0 * kPi * k + d;
    const double oc = outside(c, lo, hi), ob = outside(best, lo, hi);
    if (oc < ob || (oc == ob && std::abs(c - previous) < std::abs(best - previous))) best = c;
  }
  return best;
}

// |cos q2| below which the split of q1 and q3 follows the previous frame (q2 within 0.057 deg
// of +-90 deg, the sequence's gimbal lock), and how far the rotation may then move (rad): the
// accuracy of a rotation written with six significant digits.
constexpr double kGimbalLock = 1e-3;
constexpr double kPoseAccuracy = 1e-6;

bool is_rotation(const Eigen::Matrix3d& r) noexcept {
  if (!r.allFinite()) return false;
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-6 &&
         r.determinant() > 0.0;
}
}  // namespace

Eigen::Vector3d principal_shoulder_angles(const Eigen::Matrix3d& r) noexcept {
  // R = R_x(a) R_y(b) R_z(c) with a = -q1, b = -q2, c = q3: R(0,2) = sin b,
  // R(1,2) = -sin a cos b, R(2,2) = cos a cos b, R(0,0) = cos b cos c, R(0,1) = -cos b sin c.
  // atan2 throughout (no asin), so q2 near +-pi/2 keeps full precision.
  const double b = std::atan2(r(0, 2), std::hypot(r(0, 0), r(0, 1)));
  double a = 0.0, c = 0.0;
  if (std::hypot(r(1, 2), r(2, 2)) > 1e-12) {
    a = std::atan2(-r(1, 2), r(2, 2));
    c = std::atan2(-r(0, 1), r(0, 0));
  } else {
    // Gimbal lock (cos b = 0: the arm points straight forward or back): only a + c (or a - c)
    // is fixed; a = 0 takes all of it into c.
    c = std::atan2(r(1, 0), r(1, 1));
  }
  return {-a, -b, c};
}

namespace {
// The triple nearest the box; `joints` = 2 judges by q1, q2 alone (a pose whose axial rotation
// is open: q3 is replaced afterwards).
Eigen::Vector3d nearest_triple(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& lower,
                               const Eigen::Vector3d& upper, const Eigen::Vector3d& previous,
                               int joints) noexcept {
  const Eigen::Vector3d p = principal_shoulder_angles(rotation);
  // The other triple of the same rotation, (a + pi, pi - b, c + pi) in the sequence's own
  // angles: (q1 + pi, -pi - q2, q3 + pi); wrap_near picks the turn of each.
  const std::array<Eigen::Vector3d, 2> triples = {
      p, Eigen::Vector3d(p[0] + kPi, -kPi - p[1], p[2] + kPi)};
  Eigen::Vector3d best = p;
  double best_out = std::numeric_limits<double>::infinity();
  double best_near = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& t : triples) {
    Eigen::Vector3d w;
    double out = 0.0;
    for (int j = 0; j < 3; ++j) {
      w[j] = wrap_near(t[j], lower[j], upper[j], previous[j]);
      if (j < joints) out += outside(w[j], lower[j], upper[j]);
    }
    const double near = (w - previous).head(joints).norm();
    if (out < best_out - 1e-12 || (std::abs(out - best_out) <= 1e-12 && near < best_near)) {
      best = w;
      best_out = out;
      best_near = near;
    }
  }
  return best;
}
}  // namespace

Eigen::Vector3d shoulder_angles_near(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& lower,
                                     const Eigen::Vector3d& upper,
                                     const Eigen::Vector3d& previous) noexcept {
  return nearest_triple(rotation, lower, upper, previous, 3);
}

Result<ModelTrack> model_joints(const ArmTrack& arm, const fields::UpperLimb4& model) {
  if (arm.side != model.side())
    return make_error("the recording's " + std::string(fields::to_string(arm.side)) +
                                       " arm cannot be mapped to a " +
                                       std::string(fields::to_string(model.side())) + " arm model");
  const fields::ModelInfo& info = model.info();
  const Eigen::Vector3d lower(info.lower[0], info.lower[1], info.lower[2]);
  const Eigen::Vector3d upper(info.upper[0], info.upper[1], info.upper[2]);
  const std::size_t n = arm.frames.size();
  ModelTrack track;
  track.side = arm.side;
  track.q.resize(n);
  track.axial_held.assign(n, 0);
  track.within_limits.assign(n, 0);
  // The shoulder's middle, the tie-break of the first frame.
  Eigen::Vector3d previous = 0.5 * (lower + upper);
  for (std::size_t i = 0; i < n; ++i) {
    const HumerusPose& pose = arm.frames[i];
    if (!is_rotation(pose.rotation) || !std::isfinite(pose.elbow_flexion)) {
      std::ostringstream s;
      s << "frame " << i + 1 << " of the " << fields::to_string(arm.side)
        << " arm: the humerus orientation is not a finite rotation";
      return make_error(s.str());
    }
    Eigen::Vector3d t =
        nearest_triple(pose.rotation, lower, upper, previous, pose.axial_defined ? 3 : 2);
    const double cos_q2 = std::abs(std::cos(t[1]));
    if (i > 0 && cos_q2 < kGimbalLock) {
      // The arm points (nearly) straight forward or back: q1 and q3 both turn it about its own
      // axis. Every q1 within kPoseAccuracy / cos q2 of this triple's reproduces the rotation
      // to kPoseAccuracy; of those, the one nearest the previous frame's q1 is taken, so that
      // noise in the recording does not throw q1 and q3 about. q2, q3 then solve
      // R_x(q1) R = R_y(-q2) R_z(q3).
      const double half = kPoseAccuracy / std::max(cos_q2, 1e-300);
      const double q1 = std::clamp(previous[0], t[0] - half, t[0] + half);
      const Eigen::Matrix3d r = Eigen::AngleAxisd(q1, Eigen::Vector3d::UnitX()) * pose.rotation;
      t[0] = q1;
      t[1] = wrap_near(-std::atan2(r(0, 2), r(2, 2)), lower[1], upper[1], previous[1]);
      t[2] = wrap_near(std::atan2(r(1, 0), r(1, 1)), lower[2], upper[2], previous[2]);
    }
    track.q[i] << t, pose.elbow_flexion - 0.5 * kPi;
    previous = t;
  }
  // Axial rotation where the recording leaves it open: the nearest defined frame's q3 (earlier
  // first), with q1, q2 of the frame itself. q1 and q2 depend only on the upper arm's
  // direction, the third column of R_s, which every pose fixes -- unless q2 = +-pi/2, where
  // the triple's split of the turn about the vertical is the gimbal lock's.
  std::vector<std::size_t> defined;
  for (std::size_t i = 0; i < n; ++i)
    if (arm.frames[i].axial_defined) defined.push_back(i);
  std::size_t next = 0;  // index into `defined` of the first defined frame at or after i
  for (std::size_t i = 0; i < n; ++i) {
    while (next < defined.size() && defined[next] < i) ++next;
    if (arm.frames[i].axial_defined) continue;
    track.axial_held[i] = 1;
    double q3 = 0.0;
    if (next > 0)
      q3 = track.q[defined[next - 1]][2];
    else if (next < defined.size())
      q3 = track.q[defined[next]][2];
    // The triple's q1, q2 already fit the upper arm (the third column of R_s is
    // R_x(-q1) R_y(-q2) e_z whatever q3, and the triple was chosen by q1, q2 alone), so only
    // q3 is replaced.
    track.q[i][2] = wrap_near(q3, lower[2], upper[2], q3);
  }
  for (std::size_t i = 0; i < n; ++i)
    track.within_limits[i] = fields::check_within_limits(info, track.q[i], "q") ? 1 : 0;
  return track;
}

}  // namespace csef::motion
