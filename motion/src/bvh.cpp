#include "csef/motion/bvh.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

#include <Eigen/Geometry>

#include "csef/fields/numbers.hpp"
#include "text_scan.hpp"

namespace csef::motion {
namespace {
using fields::kPi;
using text::iequals;
using text::quoted;
using text::trim;
bool parse_number(std::string_view s, double& out) noexcept { return text::parse_finite(s, out); }
constexpr double kDegree = kPi / 180.0;
// Deepest hierarchy and most joints read: exporters write tens of joints a few levels deep;
// the bounds keep a hostile file from exhausting the stack or the memory.
constexpr int kMaxDepth = 128;
constexpr std::size_t kMaxJoints = 4096;
// Below this elbow flexion the forearm lies too close to the humerus axis to fix the rotation
// about it (docs/motion.md, "BVH"): the axial rotation is held from a neighbouring frame.
constexpr double kStraightElbow = 10.0 * kDegree;

enum class Channel { Xpos, Ypos, Zpos, Xrot, Yrot, Zrot };

struct Joint {
  std::string name;
  int parent = -1;
  int line = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<Channel> channels;
  std::size_t first_channel = 0;  // index of its first value in a frame line
  bool end_site = false;
};

struct Token {
  std::string_view text;
  int line = 0;
};

std::string at_line(int line) { return "line " + std::to_string(line) + ": "; }

// The hierarchy's tokens with their lines, up to (not including) MOTION; `rest` is where the
// MOTION section starts in the text.
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}
  bool next(Token& t) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') ++line_;
      if (!std::isspace(static_cast<unsigned char>(c))) break;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    t = {text_.substr(start, pos_ - start), line_};
    return true;
  }
  std::size_t pos() const { return pos_; }
  int line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

bool channel_of(std::string_view s, Channel& c) {
  static constexpr std::array<std::pair<std::string_view, Channel>, 6> names = {{
      {"Xposition", Channel::Xpos}, {"Yposition", Channel::Ypos}, {"Zposition", Channel::Zpos},
      {"Xrotation", Channel::Xrot}, {"Yrotation", Channel::Yrot}, {"Zrotation", Channel::Zrot}}};
  for (const auto& [n, v] : names)
    if (iequals(s, n)) return c = v, true;
  return false;
}

class HierarchyParser {
 public:
  HierarchyParser(Lexer& lex, std::vector<Joint>& joints) : lex_(lex), joints_(joints) {}

  // ROOT name { ... } (and further ROOTs, which are read and ignored by the arms' search only
  // when they hold no arm: all joints are kept).
  Result<void> parse() {
    Token t;
    if (!lex_.next(t) || !iequals(t.text, "HIERARCHY"))
      return make_error("does not start with HIERARCHY (not a BVH file)");
    bool any = false;
    while (lex_.next(t)) {
      if (iequals(t.text, "MOTION")) {
        if (!any) return make_error(at_line(t.line) + "MOTION before any ROOT joint");
        motion_line_ = t.line;
        return {};
      }
      if (!iequals(t.text, "ROOT"))
        return make_error(at_line(t.line) + "expected ROOT or MOTION, found " + quoted(t.text));
      if (Result<void> r = joint(-1, 0, false); !r) return r;
      any = true;
    }
    return make_error("no MOTION section (the file ends in the hierarchy)");
  }
  int motion_line() const { return motion_line_; }

 private:
  Result<void> expect(std::string_view what, Token& t) {
    if (!lex_.next(t)) return make_error("the file ends in the hierarchy (expected " + std::string(what) + ")");
    return {};
  }

  Result<void> number(double& v) {
    Token t;
    if (Result<void> r = expect("a number", t); !r) return r;
    if (!parse_number(t.text, v))
      return make_error(at_line(t.line) + quoted(t.text) + " is not a finite number");
    return {};
  }

  // After ROOT/JOINT (name next) or "End Site" (site = true: no name, no channels).
  Result<void> joint(int parent, int depth, bool site) {
    if (depth > kMaxDepth) return make_error("the hierarchy is deeper than " + std::to_string(kMaxDepth) + " joints");
    if (joints_.size() >= kMaxJoints) return make_error("more than " + std::to_string(kMaxJoints) + " joints");
    Joint j;
    j.parent = parent;
    j.end_site = site;
    Token t;
    if (Result<void> r = expect(site ? "Site" : "a joint name", t); !r) return r;
    j.line = t.line;
    if (site) {
      if (!iequals(t.text, "Site")) return make_error(at_line(t.line) + "expected 'End Site'");
      j.name = joints_[static_cast<std::size_t>(parent)].name + " end site";
    } else {
      if (t.text == "{") return make_error(at_line(t.line) + "a joint without a name");
      j.name = std::string(t.text);
    }
    if (Result<void> r = expect("'{'", t); !r) return r;
    if (t.text != "{") return make_error(at_line(t.line) + "expected '{' after " + quoted(j.name) + ", found " + quoted(t.text));
    if (Result<void> r = expect("OFFSET", t); !r) return r;
    if (!iequals(t.text, "OFFSET"))
      return make_error(at_line(t.line) + "expected OFFSET in " + quoted(j.name) + ", found " + quoted(t.text));
    for (int k = 0; k < 3; ++k)
      if (Result<void> r = number(j.offset[k]); !r) return r;
    const int self = static_cast<int>(joints_.size());
    Token next;
    if (Result<void> r = expect("CHANNELS or '}'", next); !r) return r;
    if (!site) {
      if (!iequals(next.text, "CHANNELS"))
        return make_error(at_line(next.line) + "expected CHANNELS in " + quoted(j.name) + ", found " + quoted(next.text));
      Token n;
      if (Result<void> r = expect("a channel count", n); !r) return r;
      double count = 0;
      if (!parse_number(n.text, count) || count < 0 || count > 6 || count != std::floor(count))
        return make_error(at_line(n.line) + "CHANNELS " + quoted(n.text) + ": a count of 0 to 6");
      for (int k = 0; k < static_cast<int>(count); ++k) {
        Token c;
        if (Result<void> r = expect("a channel name", c); !r) return r;
        Channel ch;
        if (!channel_of(c.text, ch))
          return make_error(at_line(c.line) + "unknown channel " + quoted(c.text) +
                            " (Xposition ... Zrotation)");
        if (std::find(j.channels.begin(), j.channels.end(), ch) != j.channels.end())
          return make_error(at_line(c.line) + "channel " + quoted(c.text) + " twice in " + quoted(j.name));
        j.channels.push_back(ch);
      }
      j.first_channel = channel_count_;
      channel_count_ += j.channels.size();
      if (Result<void> r = expect("JOINT, End Site or '}'", next); !r) return r;
    }
    joints_.push_back(std::move(j));
    while (next.text != "}") {
      if (site) return make_error(at_line(next.line) + "expected '}' to close the End Site");
      if (iequals(next.text, "JOINT")) {
        if (Result<void> r = joint(self, depth + 1, false); !r) return r;
      } else if (iequals(next.text, "End")) {
        if (Result<void> r = joint(self, depth + 1, true); !r) return r;
      } else {
        return make_error(at_line(next.line) + "expected JOINT, End Site or '}', found " + quoted(next.text));
      }
      if (Result<void> r = expect("'}'", next); !r) return r;
    }
    return {};
  }

 public:
  std::size_t channel_count() const { return channel_count_; }

 private:
  Lexer& lex_;
  std::vector<Joint>& joints_;
  std::size_t channel_count_ = 0;
  int motion_line_ = 0;
};

// ---- MOTION: Frames, Frame Time, then one line of values per frame.

// The lines of `text` from `pos` on, each with its number.
class Lines {
 public:
  Lines(std::string_view text, std::size_t pos, int line) : text_(text), pos_(pos), line_(line) {}
  bool next(std::string_view& out, int& number) {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view l = trim(text_.substr(pos_, end - pos_));
      number = line_++;
      pos_ = end + 1;
      if (!l.empty()) return out = l, true;
    }
    return false;
  }

 private:
  std::string_view text_;
  std::size_t pos_;
  int line_;
};

// "Frames: N" or "Frame Time: dt": the value after `key`.
Result<std::string_view> keyed(Lines& lines, std::string_view key) {
  std::string_view l;
  int n = 0;
  if (!lines.next(l, n)) return make_error("the file ends before '" + std::string(key) + "'");
  if (l.size() < key.size() || !iequals(l.substr(0, key.size()), key))
    return make_error(at_line(n) + "expected '" + std::string(key) + "', found " + quoted(l));
  return trim(l.substr(key.size()));
}

// ---- the arms: which joints, found by name.

std::string normalised(std::string_view name) {
  const std::size_t colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string out;
  for (char c : name)
    if (c != '_' && c != '-' && c != ' ' && c != '.')
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The names exporters give the arm's three joints (docs/motion.md, "BVH", joint names), in order of
// preference, for the right arm ("Right"/"R" becomes "Left"/"L" for the left).
const std::array<std::vector<std::string>, 3>& right_names() {
  static const std::array<std::vector<std::string>, 3> names = {{
      {"RightArm", "RightUpperArm", "RightUpArm", "RUArm", "rShldr", "R_UpperArm", "UpperArm_R",
       "RightHumerus"},
      {"RightForeArm", "RightLowerArm", "RightLowArm", "RFArm", "rForeArm", "R_Forearm",
       "Forearm_R", "RightElbow"},
      {"RightHand", "RightWrist", "RHand", "rHand", "R_Hand", "Hand_R"}}};
  return names;
}

std::string left_of(const std::string& right) {
  std::string s = right;
  for (const char* from : {"Right", "right"})
    if (std::size_t p = s.find(from); p != std::string::npos) return s.replace(p, 5, s[p] == 'R' ? "Left" : "left");
  if (std::size_t p = s.find("_R"); p != std::string::npos && p + 2 == s.size()) return s.replace(p, 2, "_L");
  if (std::size_t p = s.find("R_"); p == 0) return s.replace(0, 2, "L_");
  if (s[0] == 'R') return "L" + s.substr(1);
  if (s[0] == 'r') return "l" + s.substr(1);
  return s;
}

const char* const kPartNames[3] = {"upper arm", "forearm", "hand"};
const char* const kPartKeys[3] = {"upper_arm", "forearm", "hand"};

Result<int> find_joint(const std::vector<Joint>& joints, fields::Side side, int part,
                       const std::string& given) {
  const std::string which = std::string(fields::to_string(side)) + " " + kPartNames[part];
  if (!given.empty()) {
    for (std::size_t i = 0; i < joints.size(); ++i)
      if (!joints[i].end_site && joints[i].name == given) return static_cast<int>(i);
    return make_error("no joint named " + quoted(given) + " for the " + which);
  }
  std::string tried;
  for (const std::string& r : right_names()[static_cast<std::size_t>(part)]) {
    const std::string candidate = side == fields::Side::Right ? r : left_of(r);
    const std::string key = normalised(candidate);
    for (std::size_t i = 0; i < joints.size(); ++i)
      if (!joints[i].end_site && normalised(joints[i].name) == key) return static_cast<int>(i);
    tried += (tried.empty() ? "" : ", ") + candidate;
  }
  return make_error("no " + which + " joint (tried " + tried + "; the joint names can be given: " +
                    std::string(fields::to_string(side)) + "_" + kPartKeys[part] + ")");
}

bool is_ancestor(const std::vector<Joint>& joints, int ancestor, int j) {
  for (int k = joints[static_cast<std::size_t>(j)].parent; k >= 0; k = joints[static_cast<std::size_t>(k)].parent)
    if (k == ancestor) return true;
  return false;
}

Eigen::Matrix3d elementary(Channel c, double angle_rad) {
  const Eigen::Vector3d axis = c == Channel::Xrot   ? Eigen::Vector3d::UnitX()
                               : c == Channel::Yrot ? Eigen::Vector3d::UnitY()
                                                    : Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

// Forward kinematics of one frame (values = the frame's channels; nullptr: the rest pose):
// every joint's position and global rotation. A joint's translation from its parent is its
// OFFSET, or its position channels where it has all three (they then hold the offset).
void forward(const std::vector<Joint>& joints, const double* values,
             std::vector<Eigen::Vector3d>& position, std::vector<Eigen::Matrix3d>& rotation) {
  position.resize(joints.size());
  rotation.resize(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    Eigen::Matrix3d local = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = j.offset;
    if (values) {
      Eigen::Vector3d pos = j.offset;
      int position_channels = 0;
      for (std::size_t k = 0; k < j.channels.size(); ++k) {
        const double v = values[j.first_channel + k];
        switch (j.channels[k]) {
          case Channel::Xpos: pos[0] = v, ++position_channels; break;
          case Channel::Ypos: pos[1] = v, ++position_channels; break;
          case Channel::Zpos: pos[2] = v, ++position_channels; break;
          default: local = local * elementary(j.channels[k], v * kDegree);
        }
      }
      if (position_channels == 3) translation = pos;
    }
    if (j.parent < 0) {
      position[i] = translation;
      rotation[i] = local;
    } else {
      const std::size_t p = static_cast<std::size_t>(j.parent);
      position[i] = position[p] + rotation[p] * translation;
      rotation[i] = rotation[p] * local;
    }
  }
}

struct ArmJoints {
  fields::Side side;
  int upper_arm, forearm, hand;
};

int common_ancestor(const std::vector<Joint>& joints, int a, int b) {
  for (int x = joints[static_cast<std::size_t>(a)].parent; x >= 0; x = joints[static_cast<std::size_t>(x)].parent)
    if (x == b || is_ancestor(joints, x, b)) return x;
  return -1;
}

}  // namespace

Result<void> set_joint_name(BvhJointNames& names, std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos)
    return make_error(quoted(assignment) + ": expected KEY=NAME, e.g. right_upper_arm=RightArm");
  const std::string_view key = trim(assignment.substr(0, eq)), value = trim(assignment.substr(eq + 1));
  std::string* slots[6] = {&names.right_upper_arm, &names.right_forearm, &names.right_hand,
                           &names.left_upper_arm,  &names.left_forearm,  &names.left_hand};
  std::string keys;
  for (int k = 0; k < 6; ++k) {
    const std::string name = std::string(k < 3 ? "right_" : "left_") + kPartKeys[k % 3];
    keys += (k ? ", " : "") + name;
    if (key != name) continue;
    if (value.empty()) return make_error(quoted(assignment) + ": an empty joint name");
    *slots[k] = std::string(value);
    return {};
  }
  return make_error(quoted(assignment) + ": unknown joint " + quoted(key) + " (" + keys + ")");
}

Result<Recording> read_bvh(std::string_view text, const std::string& name,
                           const BvhJointNames& given) {
  auto fail = [&](const std::string& what) { return make_error(name + ": " + what); };
  std::vector<Joint> joints;
  Lexer lex(text);
  HierarchyParser hierarchy(lex, joints);
  if (Result<void> h = hierarchy.parse(); !h) return fail(h.error());
  const std::size_t channels = hierarchy.channel_count();

  Lines lines(text, lex.pos(), lex.line());
  Result<std::string_view> frames_text = keyed(lines, "Frames:");
  if (!frames_text) return fail(frames_text.error());
  double frames_value = 0.0;
  if (!parse_number(*frames_text, frames_value) || frames_value < 0 ||
      frames_value != std::floor(frames_value))
    return fail("Frames " + quoted(*frames_text) + " is not a frame count");
  if (frames_value > static_cast<double>(kMaxFrames))
    return fail("Frames " + quoted(*frames_text) + ": more than " + std::to_string(kMaxFrames) +
                " frames");
  const std::size_t frames = static_cast<std::size_t>(frames_value);
  if (frames == 0) return fail("Frames: 0 (no motion to assess)");
  Result<std::string_view> time_text = keyed(lines, "Frame Time:");
  if (!time_text) return fail(time_text.error());
  double dt = 0.0;
  if (!parse_number(*time_text, dt) || dt <= 0.0)
    return fail("Frame Time " + quoted(*time_text) + " is not a positive number of seconds");
  // Every value takes at least two bytes ("0 "): a count the text cannot hold is refused
  // before anything is allocated.
  if (channels > 0 && frames > text.size() / (2 * channels) + 1)
    return fail("Frames: " + std::to_string(frames) + " frames of " + std::to_string(channels) +
                " channels cannot fit in " + std::to_string(text.size()) + " bytes (truncated?)");

  std::vector<double> values(frames * channels);
  std::string_view line;
  int number = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    if (!lines.next(line, number))
      return fail("Frames: " + std::to_string(frames) + ", but the file ends after " +
                  std::to_string(f) + " frame lines (truncated)");
    std::size_t count = 0;
    std::size_t p = 0;
    while (p < line.size()) {
      while (p < line.size() && std::isspace(static_cast<unsigned char>(line[p]))) ++p;
      if (p >= line.size()) break;
      std::size_t e = p;
      while (e < line.size() && !std::isspace(static_cast<unsigned char>(line[e]))) ++e;
      const std::string_view tok = line.substr(p, e - p);
      if (count < channels && !parse_number(tok, values[f * channels + count]))
        return fail(at_line(number) + "value " + std::to_string(count + 1) + " " + quoted(tok) +
                    " is not a finite number");
      ++count;
      p = e;
    }
    if (count != channels)
      return fail(at_line(number) + std::to_string(count) + " values, the hierarchy has " +
                  std::to_string(channels) + " channels");
  }
  if (lines.next(line, number))
    return fail(at_line(number) + "more frame lines than Frames: " + std::to_string(frames));

  // The arms.
  std::vector<ArmJoints> arms;
  for (fields::Side side : {fields::Side::Right, fields::Side::Left}) {
    const bool right = side == fields::Side::Right;
    const std::string* names[3] = {right ? &given.right_upper_arm : &given.left_upper_arm,
                                   right ? &given.right_forearm : &given.left_forearm,
                                   right ? &given.right_hand : &given.left_hand};
    int found[3];
    for (int part = 0; part < 3; ++part) {
      Result<int> j = find_joint(joints, side, part, *names[part]);
      if (!j) return fail(j.error());
      found[part] = *j;
    }
    if (!is_ancestor(joints, found[0], found[1]) || !is_ancestor(joints, found[1], found[2]))
      return fail("the " + std::string(fields::to_string(side)) + " arm's joints " +
                  quoted(joints[static_cast<std::size_t>(found[0])].name) + ", " +
                  quoted(joints[static_cast<std::size_t>(found[1])].name) + ", " +
                  quoted(joints[static_cast<std::size_t>(found[2])].name) +
                  " are not a chain (hand under forearm under upper arm)");
    arms.push_back({side, found[0], found[1], found[2]});
  }
  const int thorax = common_ancestor(joints, arms[0].upper_arm, arms[1].upper_arm);
  if (thorax < 0) return fail("the two arms are in different skeletons (no common ancestor)");

  // The thorax frame at rest (world axes): left from the right shoulder to the left one, up
  // from the root to the shoulders' midpoint, made orthogonal to left; carried by the thorax
  // joint's rotation at every frame.
  std::vector<Eigen::Vector3d> pos;
  std::vector<Eigen::Matrix3d> rot;
  forward(joints, nullptr, pos, rot);
  const Eigen::Vector3d across = pos[static_cast<std::size_t>(arms[1].upper_arm)] -
                                 pos[static_cast<std::size_t>(arms[0].upper_arm)];
  const Eigen::Vector3d mid = 0.5 * (pos[static_cast<std::size_t>(arms[1].upper_arm)] +
                                     pos[static_cast<std::size_t>(arms[0].upper_arm)]);
  std::size_t root = static_cast<std::size_t>(thorax);
  while (joints[root].parent >= 0) root = static_cast<std::size_t>(joints[root].parent);
  Eigen::Vector3d rise = mid - pos[root];
  if (across.norm() < 1e-9) return fail("the two shoulders coincide at rest");
  const Eigen::Vector3d left0 = across.normalized();
  rise -= rise.dot(left0) * left0;
  if (rise.norm() < 1e-6 * across.norm())
    return fail("the shoulders' midpoint is level with the root at rest: no up direction for the thorax");
  const Eigen::Vector3d up0 = rise.normalized();
  Eigen::Matrix3d thorax0;
  thorax0 << left0.cross(up0), left0, up0;  // columns: forward, left, up (world, at rest)

  Recording rec;
  rec.format = "bvh";
  rec.time_s.resize(frames);
  for (std::size_t f = 0; f < frames; ++f) rec.time_s[f] = static_cast<double>(f) * dt;
  for (const ArmJoints& a : arms) {
    ArmTrack track;
    track.side = a.side;
    track.source = joints[static_cast<std::size_t>(a.upper_arm)].name + ", " +
                   joints[static_cast<std::size_t>(a.forearm)].name + ", " +
                   joints[static_cast<std::size_t>(a.hand)].name;
    track.frames.resize(frames);
    rec.arms.push_back(std::move(track));
  }
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  for (std::size_t f = 0; f < frames; ++f) {
    forward(joints, values.data() + f * channels, pos, rot);
    const Eigen::Matrix3d to_thorax = (rot[static_cast<std::size_t>(thorax)] * thorax0).transpose();
    for (std::size_t k = 0; k < arms.size(); ++k) {
      const ArmJoints& a = arms[k];
      Eigen::Vector3d upper = to_thorax * (pos[static_cast<std::size_t>(a.forearm)] -
                                           pos[static_cast<std::size_t>(a.upper_arm)]);
      Eigen::Vector3d fore = to_thorax * (pos[static_cast<std::size_t>(a.hand)] -
                                          pos[static_cast<std::size_t>(a.forearm)]);
      if (upper.norm() < 1e-9 || fore.norm() < 1e-9)
        return fail("frame " + std::to_string(f + 1) + ": the " +
                    std::string(fields::to_string(a.side)) + " arm's joints coincide");
      if (a.side == fields::Side::Left) upper = mirror * upper, fore = mirror * fore;
      const Eigen::Vector3d u = upper.normalized(), v = fore.normalized();
      HumerusPose& pose = rec.arms[k].frames[f];
      pose.elbow_flexion = std::atan2(u.cross(v).norm(), u.dot(v));
      pose.axial_defined = pose.elbow_flexion >= kStraightElbow;
      const Eigen::Vector3d z = -u;
      Eigen::Vector3d x = v - v.dot(u) * u;
      if (x.norm() < 1e-12) {
        // Straight elbow: any perpendicular (model_joints holds the axial rotation).
        x = std::abs(z[0]) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        x -= x.dot(z) * z;
      }
      x.normalize();
      pose.rotation << x, z.cross(x), z;
    }
  }
  return rec;
}

}  // namespace csef::motion
