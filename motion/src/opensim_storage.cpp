#include "csef/motion/opensim_storage.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <system_error>
#include <vector>

#include <Eigen/Geometry>

#include "csef/fields/numbers.hpp"
#include "text_scan.hpp"

namespace csef::motion {
namespace {
using fields::kPi;
using text::quoted;
using text::trim;

// Axes. OpenSim's ground and thorax/torso frames: X forward, Y up, Z to the right. The model's
// body frame (docs/conventions.md section 2): x forward, y left, z up. So a vector v in OpenSim's
// axes is P v in the model's, P = [1 0 0; 0 0 -1; 0 1 0] (model x = X, y = -Z, z = Y; det +1),
// and a rotation R in OpenSim's axes is P R P^T in the model's. At all-zero coordinates each
// model below puts the humerus frame parallel to the thorax's (arm hanging along -Y, the elbow
// axis along +Z, the forearm swinging toward +X when the elbow flexes), which is the model's
// humerus frame at R_s = I: no fixed offset is needed.
Eigen::Matrix3d to_model_axes(const Eigen::Matrix3d& r_opensim) noexcept {
  Eigen::Matrix3d p;
  p << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return p * r_opensim * p.transpose();
}

// A left arm's rotation in OpenSim's axes mirrored into the right arm's convention: the mirror
// Z -> -Z (the model's y -> -y), M R M with M = diag(1, 1, -1).
Eigen::Matrix3d mirror_z(const Eigen::Matrix3d& r) noexcept {
  const Eigen::Vector3d m(1.0, 1.0, -1.0);
  return m.asDiagonal() * r * m.asDiagonal();
}

// A CustomJoint's rotation about `axis` (the .osim's TransformAxis, in the frame the previous
// rotations left: OpenSim applies rotation1, 2, 3 body-fixed, R = R1 R2 R3).
Eigen::Matrix3d about(const Eigen::Vector3d& axis, double angle) noexcept {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// The joint axes as the .osim files give them (docs/motion_opensim.md).
// Holzbaur et al. 2005 (shoulder0, shoulder1, shoulder2 joints): elv_angle and shoulder_rot
// about the thorax's near-vertical axis, shoulder_elv about a near -X axis.
const Eigen::Vector3d kHolzbaurY(0.0048, 0.99908918, 0.04240001);
const Eigen::Vector3d kHolzbaurElv(-0.99826136, 0.0023, 0.05889802);
// Arm26 (r_shoulder joint): r_shoulder_elev about a near +Z axis.
const Eigen::Vector3d kArm26Elev(-0.05889802, 0.0023, 0.99826136);

enum class Set { Holzbaur, Rajagopal, Arm26 };

struct ColumnSet {
  Set set;
  fields::Side side;
  const char* model;
  std::array<const char*, 4> columns;  // shoulder 1..3, elbow; nullptr where the model has none
};

// Right arm first within each model; the first complete set of a side is taken.
constexpr std::array<ColumnSet, 4> kSets = {{
    {Set::Holzbaur, fields::Side::Right, "Holzbaur 2005",
     {"elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion"}},
    {Set::Rajagopal, fields::Side::Right, "Rajagopal 2015",
     {"arm_flex_r", "arm_add_r", "arm_rot_r", "elbow_flex_r"}},
    {Set::Arm26, fields::Side::Right, "Arm26", {"r_shoulder_elev", nullptr, nullptr, "r_elbow_flex"}},
    {Set::Rajagopal, fields::Side::Left, "Rajagopal 2015",
     {"arm_flex_l", "arm_add_l", "arm_rot_l", "elbow_flex_l"}},
}};

// The humerus orientation in the thorax (OpenSim's axes, the arm's own side) of set `s`.
Eigen::Matrix3d opensim_rotation(Set s, fields::Side side, const std::array<double, 3>& c) noexcept {
  switch (s) {
    case Set::Holzbaur:
      // R = R(y, elv_angle) R(x, shoulder_elv) R(y, shoulder1_r2) R(y, shoulder_rot), with the
      // model's coupler shoulder1_r2 = -elv_angle: elevation in a plane, ISB Y-X-Y.
      return about(kHolzbaurY, c[0]) * about(kHolzbaurElv, c[1]) * about(kHolzbaurY, -c[0]) *
             about(kHolzbaurY, c[2]);
    case Set::Rajagopal:
      // acromial_r: Z (arm_flex), X (arm_add), Y (arm_rot); acromial_l: Z, -X, -Y.
      if (side == fields::Side::Right)
        return about(Eigen::Vector3d::UnitZ(), c[0]) * about(Eigen::Vector3d::UnitX(), c[1]) *
               about(Eigen::Vector3d::UnitY(), c[2]);
      return about(Eigen::Vector3d::UnitZ(), c[0]) * about(-Eigen::Vector3d::UnitX(), c[1]) *
             about(-Eigen::Vector3d::UnitY(), c[2]);
    case Set::Arm26:
      return about(kArm26Elev, c[0]);
  }
  return Eigen::Matrix3d::Identity();
}

// Whitespace-separated fields (tabs or spaces), at most `limit` + 1 kept (the caller reports
// a count above `limit` without storing the rest).
std::size_t split(std::string_view line, std::vector<std::string_view>& out, std::size_t limit) {
  out.clear();
  std::size_t count = 0, i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (count <= limit) out.push_back(line.substr(i, j - i));
    ++count;
    i = j;
  }
  return count;
}

bool parse_double(std::string_view s, double& v) noexcept {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

bool parse_count(std::string_view s, std::uint64_t& v) noexcept {
  s = trim(s);
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

// A column's coordinate name: the label itself, or, in OpenSim 4's states files (a forward
// simulation's states, a Moco solution, inverse kinematics' states output), the coordinate of a
// `/jointset/<joint>/<coordinate>/value` path; empty for any other path (its `/speed`, a
// muscle's `/activation`, ...), which no coordinate set names.
std::string_view coordinate_of(std::string_view label) noexcept {
  if (label.empty() || label.front() != '/') return label;
  constexpr std::string_view kJointSet = "/jointset/", kValue = "/value";
  if (label.size() <= kJointSet.size() + kValue.size() || label.substr(0, kJointSet.size()) != kJointSet ||
      label.substr(label.size() - kValue.size()) != kValue)
    return {};
  const std::string_view rest =  // <joint>/<coordinate>
      label.substr(kJointSet.size(), label.size() - kJointSet.size() - kValue.size());
  const std::size_t slash = rest.find('/');
  if (slash == 0 || slash == std::string_view::npos || rest.find('/', slash + 1) != std::string_view::npos)
    return {};
  return rest.substr(slash + 1);
}

std::string known_sets() {
  return "Holzbaur 2005 (elv_angle, shoulder_elv, shoulder_rot, elbow_flexion), "
         "Rajagopal 2015 / Hamner 2010 (arm_flex_r, arm_add_r, arm_rot_r, elbow_flex_r or "
         "arm_flex_l, arm_add_l, arm_rot_l, elbow_flex_l), Arm26 (r_shoulder_elev, r_elbow_flex)";
}
}  // namespace

Result<Recording> read_opensim_storage(std::string_view text, std::string_view format,
                                       const std::string& name) {
  const auto fail = [&name](const std::string& what) { return make_error(name + ": " + what); };
  const auto fail_at = [&name](std::size_t line, const std::string& what) {
    return make_error(name + ": line " + std::to_string(line) + ": " + what);
  };
  if (format != "mot" && format != "sto") return fail("the format must be mot or sto");
  if (trim(text).empty()) return fail("empty input");
  if (text.size() > kMaxRecordingBytes) return fail("larger than the recording size limit");

  std::size_t pos = 0, line_no = 0;
  const auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    const std::size_t nl = text.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
    line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    return true;
  };

  // Header up to `endheader`. inDegrees absent: OpenSim's Storage default, radians.
  bool have_degrees = false, in_degrees = false, have_rows = false, have_columns = false;
  std::uint64_t n_rows = 0, n_columns = 0;
  bool ended = false;
  std::string_view line;
  while (next_line(line)) {
    const std::string_view t = trim(line);
    if (t == "endheader") {
      ended = true;
      break;
    }
    std::string_view key, value;
    const std::size_t eq = t.find('=');
    if (eq != std::string_view::npos) {
      key = trim(t.substr(0, eq));
      value = trim(t.substr(eq + 1));
    } else {
      // The older .mot header: "datarows 100", "datacolumns 5".
      const std::size_t sp = t.find_first_of(" \t");
      if (sp == std::string_view::npos) continue;
      key = t.substr(0, sp);
      value = trim(t.substr(sp + 1));
    }
    if (text::iequals(key, "inDegrees")) {
      if (value == "yes" || value == "Yes" || value == "YES") {
        in_degrees = true;
      } else if (value == "no" || value == "No" || value == "NO") {
        in_degrees = false;
      } else {
        return fail_at(line_no, "inDegrees is " + quoted(value) + ", neither yes nor no");
      }
      have_degrees = true;
    } else if (text::iequals(key, "nRows") || text::iequals(key, "datarows")) {
      if (!parse_count(value, n_rows)) return fail_at(line_no, "nRows " + quoted(value) + " is not a count");
      if (n_rows > kMaxFrames)
        return fail_at(line_no, "nRows " + std::to_string(n_rows) + " exceeds the limit of " +
                                    std::to_string(kMaxFrames) + " frames");
      have_rows = true;
    } else if (text::iequals(key, "nColumns") || text::iequals(key, "datacolumns")) {
      if (!parse_count(value, n_columns))
        return fail_at(line_no, "nColumns " + quoted(value) + " is not a count");
      have_columns = true;
    }
  }
  if (!ended) return fail("no endheader line (the header must end with one)");

  // Column labels: the first non-blank line after the header.
  std::size_t labels_line = 0;
  std::vector<std::string_view> labels;
  while (next_line(line)) {
    if (trim(line).empty()) continue;
    labels_line = line_no;
    // Bounded by the line's own length: at most one label per two bytes.
    split(line, labels, line.size());
    break;
  }
  if (labels_line == 0) return fail("no column-name line after endheader");
  if (labels.empty() || labels.front() != "time")
    return fail_at(labels_line, "the first column is " + quoted(labels.empty() ? "" : labels.front()) +
                                    ", not time");
  if (have_columns && n_columns != labels.size())
    return fail_at(labels_line, "nColumns is " + std::to_string(n_columns) + " but the line names " +
                                    std::to_string(labels.size()) + " columns");

  // The coordinate sets the columns hold, each coordinate in one column only.
  std::vector<std::string_view> coordinates(labels.size());
  for (std::size_t c = 0; c < labels.size(); ++c) coordinates[c] = coordinate_of(labels[c]);
  struct Found {
    const ColumnSet* set;
    std::array<int, 4> index;
  };
  std::vector<Found> found;
  for (const ColumnSet& s : kSets) {
    bool taken = false;
    for (const Found& f : found) taken = taken || f.set->side == s.side;
    if (taken) continue;
    Found f{&s, {-1, -1, -1, -1}};
    bool complete = true;
    for (int k = 0; k < 4; ++k) {
      if (s.columns[k] == nullptr) continue;
      const std::string_view want(s.columns[k]);
      const auto it = std::find(coordinates.begin(), coordinates.end(), want);
      if (it == coordinates.end()) {
        complete = false;
        break;
      }
      f.index[k] = static_cast<int>(it - coordinates.begin());
      if (const auto again = std::find(it + 1, coordinates.end(), want); again != coordinates.end())
        return fail_at(labels_line, "coordinate " + quoted(want) + " is in two columns, " +
                                        quoted(labels[static_cast<std::size_t>(f.index[k])]) + " and " +
                                        quoted(labels[static_cast<std::size_t>(again - coordinates.begin())]));
    }
    if (complete) found.push_back(f);
  }
  if (found.empty())
    return fail_at(labels_line, "no coordinate set of a known arm model; the columns of one of " +
                                    known_sets() + " are needed");
  // Right arm first.
  std::stable_sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    return a.set->side == fields::Side::Right && b.set->side != fields::Side::Right;
  });

  Recording rec;
  rec.format = std::string(format);
  const double unit = in_degrees ? kPi / 180.0 : 1.0;
  if (!have_degrees)
    rec.notes.push_back("inDegrees absent: angles read as radians (OpenSim's default)");
  for (const Found& f : found) {
    ArmTrack arm;
    arm.side = f.set->side;
    std::string src = std::string(f.set->model) + ": ";
    for (int k = 0; k < 4; ++k) {
      if (f.set->columns[k] == nullptr) continue;
      if (src.back() != ' ') src += ", ";
      src += f.set->columns[k];
    }
    arm.source = src;
    rec.arms.push_back(std::move(arm));
    if (f.set->set == Set::Arm26)
      rec.notes.push_back(
          "Arm26 is planar: shoulder adduction and axial rotation, absent from the file, taken as 0");
    if (f.set->set == Set::Holzbaur)
      rec.notes.push_back("Holzbaur 2005: shoulder1_r2 taken as -elv_angle (the model's coupler)");
  }

  // Rows: reserve no more than the header promises and the text could hold.
  const std::size_t width = labels.size();
  const std::size_t room = (text.size() - std::min(pos, text.size())) / (2 * width) + 1;
  const std::size_t expect = have_rows ? std::min<std::size_t>(n_rows, room) : std::min(room, kMaxFrames);
  rec.time_s.reserve(std::min<std::size_t>(expect, 1u << 20));
  for (ArmTrack& a : rec.arms) a.frames.reserve(rec.time_s.capacity());

  std::vector<std::string_view> values;
  std::vector<double> row(width);
  while (next_line(line)) {
    if (trim(line).empty()) continue;
    const std::size_t count = split(line, values, width);
    if (count != width)
      return fail_at(line_no, std::to_string(count) + " values, but the column line names " +
                                  std::to_string(width) + " columns");
    if (rec.time_s.size() >= kMaxFrames)
      return fail_at(line_no, "more than " + std::to_string(kMaxFrames) + " rows");
    for (std::size_t c = 0; c < width; ++c) {
      double v = 0.0;
      if (!parse_double(values[c], v) || !std::isfinite(v))
        return fail_at(line_no, "column " + quoted(labels[c]) + ": " + quoted(values[c]) +
                                    " is not a finite number");
      row[c] = v;
    }
    if (!rec.time_s.empty() && !(row[0] > rec.time_s.back())) {
      std::ostringstream s;
      s.precision(17);
      s << "time " << row[0] << " does not follow " << rec.time_s.back()
        << " (time must increase strictly)";
      return fail_at(line_no, s.str());
    }
    rec.time_s.push_back(row[0]);
    for (std::size_t a = 0; a < found.size(); ++a) {
      const Found& f = found[a];
      std::array<double, 3> c{0.0, 0.0, 0.0};
      for (int k = 0; k < 3; ++k)
        if (f.index[k] >= 0) c[k] = row[static_cast<std::size_t>(f.index[k])] * unit;
      Eigen::Matrix3d r = opensim_rotation(f.set->set, f.set->side, c);
      if (f.set->side == fields::Side::Left) r = mirror_z(r);
      HumerusPose pose;
      pose.rotation = to_model_axes(r);
      // The elbow's carrying angle (its axis oblique to the humerus frame) is ignored.
      pose.elbow_flexion = row[static_cast<std::size_t>(f.index[3])] * unit;
      pose.axial_defined = true;
      rec.arms[a].frames.push_back(pose);
    }
  }
  if (have_rows && n_rows != rec.time_s.size())
    return fail("nRows is " + std::to_string(n_rows) + " but the table has " +
                std::to_string(rec.time_s.size()) + " rows");
  return rec;
}

}  // namespace csef::motion
