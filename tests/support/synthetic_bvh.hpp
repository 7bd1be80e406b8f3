// A BVH file written from known postures of the 4-DoF model, for the tests of the BVH reader
// and of the assessment: a 13-joint skeleton (hips, spine, chest, neck, head, clavicles, upper
// arms, forearms, hands) in a T-pose, whose arms take the model's q at every frame while the
// hips, spine, chest and clavicles turn at random -- so the reader has to find the thorax frame
// itself. The BVH conventions are free: the rest pose may be turned in the world (a Z-up
// file), every joint may have its own Euler order, every joint may carry position channels.
#pragma once

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace csef::test {

struct SyntheticBvhStyle {
  /// Turns the whole rest skeleton in the world (identity: Y up, facing +Z, left +X).
  Eigen::Matrix3d world = Eigen::Matrix3d::Identity();
  /// The rotation order of each joint's channels, chosen per joint from these at random.
  std::vector<std::string> orders = {"ZXY"};
  bool positions_everywhere = false;  ///< six channels on every joint, not only the root
  double body_turn = 0.6;             ///< largest random hips/spine/chest/clavicle angle (rad)
  unsigned seed = 1;
  double frame_time = 0.01;           ///< s
  int digits = 17;                    ///< significant digits of the numbers written
  std::vector<std::string> names = {"RightArm", "RightForeArm", "RightHand",
                                    "LeftArm",  "LeftForeArm",  "LeftHand"};
};

namespace synthetic_bvh_detail {
inline Eigen::Matrix3d axis_rotation(char axis, double a) {
  const Eigen::Vector3d v = axis == 'X' ? Eigen::Vector3d::UnitX()
                            : axis == 'Y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(a, v).toRotationMatrix();
}
// Angles (rad) of R = R_o0(a0) R_o1(a1) R_o2(a2) for the order o.
// Of the two triples of a rotation (a, b, c) and (a + pi, pi - b, c + pi), the one with the
// smaller angles, each in (-pi, pi], as exporters write them (near 0 for a joint near rest).
inline Eigen::Vector3d euler_of(const Eigen::Matrix3d& r, const std::string& o) {
  constexpr double kPi = 3.14159265358979323846;
  auto index = [](char c) { return c == 'X' ? 0 : c == 'Y' ? 1 : 2; };
  auto wrap = [&](double x) { return std::remainder(x, 2.0 * kPi); };
  const Eigen::Vector3d e = r.eulerAngles(index(o[0]), index(o[1]), index(o[2]));
  const Eigen::Vector3d a(wrap(e[0]), wrap(e[1]), wrap(e[2]));
  const Eigen::Vector3d b(wrap(e[0] + kPi), wrap(kPi - e[1]), wrap(e[2] + kPi));
  return a.cwiseAbs().maxCoeff() <= b.cwiseAbs().maxCoeff() ? a : b;
}
inline Eigen::Matrix3d model_shoulder(const Eigen::Vector4d& q) {
  return axis_rotation('X', -q[0]) * axis_rotation('Y', -q[1]) * axis_rotation('Z', q[2]);
}
}  // namespace synthetic_bvh_detail

/// The BVH text of the frames (q_right[i], q_left[i]) (rad, model joints), segment lengths
/// upper_arm and forearm (any unit: BVH files are in cm or m alike).
inline std::string synthetic_bvh(const std::vector<Eigen::Vector4d>& q_right,
                                 const std::vector<Eigen::Vector4d>& q_left, double upper_arm,
                                 double forearm, const SyntheticBvhStyle& style = {}) {
  using namespace synthetic_bvh_detail;
  constexpr double kRad = 180.0 / 3.14159265358979323846;
  std::mt19937_64 rng(style.seed);
  std::uniform_real_distribution<double> turn(-style.body_turn, style.body_turn);
  const Eigen::Matrix3d& w = style.world;
  // Joints in file order, with parents, offsets (in the T-pose's own axes) and orders.
  struct J {
    std::string name;
    int parent;
    Eigen::Vector3d offset;
    std::string order;
    bool end = false;
  };
  std::vector<J> js = {{"Hips", -1, {0, 90, 0}, ""},          {"Spine", 0, {0, 10, 0}, ""},
                       {"Chest", 1, {0, 30, 0}, ""},          {"Neck", 2, {0, 12, 0}, ""},
                       {"Head", 3, {0, 10, 0}, ""},           {"", 4, {0, 15, 0}, "", true},
                       {"RightShoulder", 2, {-4, 8, 0}, ""},  {style.names[0], 6, {-14, 0, 0}, ""},
                       {style.names[1], 7, {-upper_arm, 0, 0}, ""},
                       {style.names[2], 8, {-forearm, 0, 0}, ""},
                       {"", 9, {-8, 0, 0}, "", true},          {"LeftShoulder", 2, {4, 8, 0}, ""},
                       {style.names[3], 11, {14, 0, 0}, ""},   {style.names[4], 12, {upper_arm, 0, 0}, ""},
                       {style.names[5], 13, {forearm, 0, 0}, ""},
                       {"", 14, {8, 0, 0}, "", true}};
  std::uniform_int_distribution<std::size_t> pick(0, style.orders.size() - 1);
  for (J& j : js) j.order = style.orders[pick(rng)];
  auto channels = [&](const J& j, bool root) {
    std::string s = (root || style.positions_everywhere) ? "CHANNELS 6 Xposition Yposition Zposition"
                                                         : "CHANNELS 3";
    for (char c : j.order) s += std::string(" ") + c + "rotation";
    return s;
  };
  char buf[128];
  std::string text = "HIERARCHY\n";
  std::vector<int> depth(js.size(), 0);
  auto vec = [&](const Eigen::Vector3d& v) {
    // -0 written as 0, as exporters write it.
    std::snprintf(buf, sizeof buf, "%.*g %.*g %.*g", style.digits, v[0] + 0.0, style.digits,
                  v[1] + 0.0, style.digits, v[2] + 0.0);
    return std::string(buf);
  };
  for (std::size_t i = 0; i < js.size(); ++i) {
    const J& j = js[i];
    depth[i] = j.parent < 0 ? 0 : depth[static_cast<std::size_t>(j.parent)] + 1;
    // Close the blocks of the joints this one does not sit under.
    const std::string pad(static_cast<std::size_t>(depth[i]) * 2, ' ');
    text += pad + (j.parent < 0 ? "ROOT " + j.name : j.end ? "End Site" : "JOINT " + j.name) + "\n";
    text += pad + "{\n" + pad + "  OFFSET " + vec(w * j.offset) + "\n";
    if (!j.end) text += pad + "  " + channels(j, j.parent < 0) + "\n";
    const int next_depth = i + 1 < js.size() ? (js[i + 1].parent < 0 ? 0 : depth[static_cast<std::size_t>(js[i + 1].parent)] + 1) : 0;
    for (int d = depth[i]; d >= next_depth; --d) text += std::string(static_cast<std::size_t>(d) * 2, ' ') + "}\n";
  }
  std::snprintf(buf, sizeof buf, "MOTION\nFrames: %zu\nFrame Time: %.17g\n", q_right.size(), style.frame_time);
  text += buf;
  // The T-pose's thorax frame (columns forward, left, up) and the bones' rest directions.
  Eigen::Matrix3d t0;
  t0 << Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY();
  Eigen::Matrix3d c_right, c_left;  // rest bone frame -> model humerus frame
  c_right << Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY();
  // (columns: C X = Z, C Y = X, C Z = Y)
  c_left << -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY();
  // (columns: C_L X = -Z, C_L Y = X, C_L Z = -Y)
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
  for (std::size_t f = 0; f < q_right.size(); ++f) {
    std::vector<Eigen::Matrix3d> global(js.size(), Eigen::Matrix3d::Identity());
    auto random_turn = [&]() -> Eigen::Matrix3d {
      return axis_rotation('Z', turn(rng)) * axis_rotation('X', turn(rng)) * axis_rotation('Y', turn(rng));
    };
    for (std::size_t i = 0; i < js.size(); ++i) {
      const Eigen::Matrix3d parent = js[i].parent < 0 ? Eigen::Matrix3d::Identity() : global[static_cast<std::size_t>(js[i].parent)];
      global[i] = parent * w * random_turn() * w.transpose();
    }
    const Eigen::Matrix3d thorax = global[2] * w * t0;  // world from model thorax axes
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector4d& q = side == 0 ? q_right[f] : q_left[f];
      const Eigen::Matrix3d rs = side == 0 ? model_shoulder(q) : Eigen::Matrix3d(mirror * model_shoulder(q) * mirror);
      const Eigen::Matrix3d& c = side == 0 ? c_right : c_left;
      const std::size_t ua = side == 0 ? 7 : 12;
      global[ua] = thorax * rs * c * w.transpose();
      const double theta = q[3] + 3.14159265358979323846 / 2.0;
      global[ua + 1] = global[ua] * w * c.transpose() * axis_rotation('Y', -theta) * c * w.transpose();
      global[ua + 2] = global[ua + 1] * w * random_turn() * w.transpose();
    }
    std::string line;
    for (std::size_t i = 0; i < js.size(); ++i) {
      if (js[i].end) continue;
      const Eigen::Matrix3d parent = js[i].parent < 0 ? Eigen::Matrix3d::Identity() : global[static_cast<std::size_t>(js[i].parent)];
      if (js[i].parent < 0 || style.positions_everywhere) {
        const Eigen::Vector3d p = js[i].parent < 0 ? Eigen::Vector3d(w * Eigen::Vector3d(turn(rng), 90, turn(rng))) : Eigen::Vector3d(w * js[i].offset);
        line += vec(p) + " ";
      }
      const Eigen::Vector3d e = euler_of(parent.transpose() * global[i], js[i].order) * kRad;
      line += vec(e) + " ";
    }
    line.back() = '\n';
    text += line;
  }
  return text;
}

}  // namespace csef::test
