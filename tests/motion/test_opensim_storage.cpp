// OpenSim .mot/.sto joint angles (opensim_storage.hpp): each known model's coordinate set at
// postures whose model q follows by hand from the model's joint definition (docs/
// motion_opensim.md), both arms where the model has both, degrees and radians; then every
// refusal with its one line.
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "csef/motion/model_joints.hpp"
#include "csef/motion/opensim_storage.hpp"

namespace {
using csef::fields::Side;
using csef::fields::UpperLimb4;
constexpr double kOsimPi = 3.14159265358979323846;
constexpr double kOsimDeg = kOsimPi / 180.0;

// A .mot file: header (name line, inDegrees unless empty), the column line, the rows.
std::string osim_text(const std::string& columns, const std::string& rows,
                      const std::string& in_degrees = "yes") {
  std::string s = "trial\nversion=1\n";
  if (!in_degrees.empty()) s += "inDegrees=" + in_degrees + "\n";
  s += "endheader\n" + columns + "\n" + rows;
  return s;
}

// The model q of arm `side` of `rec` at frame `i`.
Eigen::Vector4d osim_q(const csef::motion::Recording& rec, Side side, std::size_t i) {
  const csef::motion::ArmTrack* arm = rec.arm(side);
  REQUIRE(arm != nullptr);
  auto m = csef::motion::model_joints(*arm, UpperLimb4(csef::fields::ArmSegments::from_height(1.75), side));
  REQUIRE(m);
  REQUIRE(i < m->q.size());
  return m->q[i];
}

void osim_check_q(const Eigen::Vector4d& got, const Eigen::Vector4d& want, double tol) {
  INFO("got " << got.transpose() << " want " << want.transpose());
  CHECK((got - want).cwiseAbs().maxCoeff() < tol);
}

// A rotation about an axis given in OpenSim's axes (X forward, Y up, Z right), built in the
// model's axes (x forward, y left, z up) by renaming the axis: (X, Y, Z) -> (X, -Z, Y).
Eigen::Matrix3d osim_about(double x, double y, double z, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d(x, -z, y).normalized()).toRotationMatrix();
}

std::string osim_error(const std::string& text) {
  auto r = csef::motion::read_opensim_storage(text, "mot", "f.mot");
  REQUIRE_FALSE(r);
  return r.error();
}
}  // namespace

TEST_CASE("opensim storage: Rajagopal single-axis postures give the model's q on both arms",
          "[motion]") {
  // acromial_r: Z (arm_flex), X (arm_add), Y (arm_rot); OpenSim Z is the model's -y, X its x,
  // Y its z: R = R_y(-flex) R_x(add) R_z(rot). So flex alone is q2, add = -q1, rot = q3.
  // acromial_l: Z, -X, -Y, mirrored (Z -> -Z): the same R in the right arm's convention.
  const std::string cols =
      "time\tarm_flex_r\tarm_add_r\tarm_rot_r\telbow_flex_r\tarm_flex_l\tarm_add_l\tarm_rot_l\t"
      "elbow_flex_l";
  const std::string rows =
      "0.00\t40\t0\t0\t90\t0\t-30\t0\t30\n"
      "0.01\t0\t-30\t0\t120\t40\t0\t0\t90\n"
      "0.02\t0\t0\t25\t0\t0\t0\t-20\t150\n"
      "0.03\t0\t0\t0\t90\t0\t0\t0\t90\n";
  auto rec = csef::motion::read_opensim_storage(osim_text(cols, rows), "mot", "f.mot");
  REQUIRE(rec);
  CHECK(rec->format == "mot");
  REQUIRE(rec->frame_count() == 4);
  REQUIRE(rec->arms.size() == 2);
  CHECK(rec->arms[0].side == Side::Right);
  CHECK(rec->arms[1].side == Side::Left);
  CHECK(rec->time_s[2] == Approx(0.02));
  const double d = kOsimDeg;
  osim_check_q(osim_q(*rec, Side::Right, 0), {0, 40 * d, 0, 0}, 1e-12);
  osim_check_q(osim_q(*rec, Side::Right, 1), {30 * d, 0, 0, 30 * d}, 1e-12);
  osim_check_q(osim_q(*rec, Side::Right, 2), {0, 0, 25 * d, -90 * d}, 1e-12);
  osim_check_q(osim_q(*rec, Side::Left, 0), {30 * d, 0, 0, -60 * d}, 1e-12);
  osim_check_q(osim_q(*rec, Side::Left, 1), {0, 40 * d, 0, 0}, 1e-12);
  osim_check_q(osim_q(*rec, Side::Left, 2), {0, 0, -20 * d, 60 * d}, 1e-12);
  // All zero: the arm hangs, the model's identity.
  for (const auto& arm : rec->arms)
    CHECK((arm.frames[3].rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("opensim storage: Rajagopal combined posture is the Z-X-Y product of the file",
          "[motion]") {
  const std::string cols = "time\tarm_flex_r\tarm_add_r\tarm_rot_r\telbow_flex_r";
  auto rec = csef::motion::read_opensim_storage(osim_text(cols, "0\t0.7\t-0.4\t0.3\t1.2\n", "no"),
                                                "sto", "f.sto");
  REQUIRE(rec);
  CHECK(rec->format == "sto");
  const Eigen::Matrix3d want =
      osim_about(0, 0, 1, 0.7) * osim_about(1, 0, 0, -0.4) * osim_about(0, 1, 0, 0.3);
  CHECK((rec->arms[0].frames[0].rotation - want).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(rec->arms[0].frames[0].elbow_flexion == 1.2);
}

TEST_CASE("opensim storage: radians when inDegrees is no or absent", "[motion]") {
  const std::string cols = "time\tarm_flex_l\tarm_add_l\tarm_rot_l\telbow_flex_l";
  auto no = csef::motion::read_opensim_storage(osim_text(cols, "0\t0.5\t0\t0\t1\n", "no"), "sto", "f");
  REQUIRE(no);
  osim_check_q(osim_q(*no, Side::Left, 0), {0, 0.5, 0, 1 - 0.5 * kOsimPi}, 1e-12);
  CHECK(no->notes.empty());
  auto absent = csef::motion::read_opensim_storage(osim_text(cols, "0\t0\t-0.5\t0\t1\n", ""), "sto", "f");
  REQUIRE(absent);
  osim_check_q(osim_q(*absent, Side::Left, 0), {0.5, 0, 0, 1 - 0.5 * kOsimPi}, 1e-12);
  REQUIRE(absent->notes.size() == 1);
  CHECK(absent->notes[0] == "inDegrees absent: angles read as radians (OpenSim's default)");
}

TEST_CASE("opensim storage: Holzbaur elevation plane and elevation reproduce the model's joints",
          "[motion]") {
  // shoulder0: elv_angle about (0.0048, 0.99908918, 0.04240001) (~Y); shoulder1: shoulder_elv
  // about (-0.99826136, 0.0023, 0.05889802) (~-X), then shoulder1_r2 = -elv_angle about ~Y;
  // shoulder2: shoulder_rot about ~Y. With the ideal axes, elv_angle = 90, shoulder_elv = 60
  // is R(Z, 60) in OpenSim's axes, 60 deg of flexion (q2); elv_angle = 0, shoulder_elv = 60,
  // shoulder_rot = -20 is R(-X, 60) R(Y, -20): q1 = 60, q3 = -20. The model's own axes lean
  // up to 3.4 deg from the ideal ones, so q agrees to that; the rotation itself is exact.
  const std::string cols = "time\telv_angle\tshoulder_elv\tshoulder_rot\telbow_flexion";
  const std::string rows = "0\t90\t60\t0\t90\n0.5\t0\t60\t-20\t45\n1\t0\t0\t0\t0\n";
  auto rec = csef::motion::read_opensim_storage(osim_text(cols, rows), "mot", "f.mot");
  REQUIRE(rec);
  REQUIRE(rec->arms.size() == 1);
  CHECK(rec->arms[0].side == Side::Right);
  const double d = kOsimDeg;
  osim_check_q(osim_q(*rec, Side::Right, 0), {0, 60 * d, 0, 0}, 0.07);
  osim_check_q(osim_q(*rec, Side::Right, 1), {60 * d, 0, -20 * d, -45 * d}, 0.07);
  // Elbow exact: theta_e = elbow_flexion, q4 = theta_e - 90 deg.
  CHECK(osim_q(*rec, Side::Right, 1)[3] == Approx(-45 * d).margin(1e-12));
  const auto y = [](double a) { return osim_about(0.0048, 0.99908918, 0.04240001, a); };
  const auto x = [](double a) { return osim_about(-0.99826136, 0.0023, 0.05889802, a); };
  const Eigen::Matrix3d want0 = y(90 * d) * x(60 * d) * y(-90 * d);
  const Eigen::Matrix3d want1 = x(60 * d) * y(-20 * d);
  CHECK((rec->arms[0].frames[0].rotation - want0).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((rec->arms[0].frames[1].rotation - want1).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((rec->arms[0].frames[2].rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.0);
  // Elevation moves the upper arm only in its plane: for elv_angle = 90 the elbow stays in
  // the sagittal plane up to the axes' lean (the third column of R_s is the upper arm, up).
  const Eigen::Vector3d up = rec->arms[0].frames[0].rotation.col(2);
  CHECK(up.x() == Approx(-std::sin(60 * d)).margin(0.06));
  CHECK(std::abs(up.y()) < 0.06);
}

TEST_CASE("opensim storage: Arm26 elevation is flexion and the missing coordinates are noted",
          "[motion]") {
  // r_shoulder: r_shoulder_elev about (-0.05889802, 0.0023, 0.99826136) (~Z): flexion.
  const std::string cols = "time\tr_shoulder_elev\tr_elbow_flex";
  auto rec = csef::motion::read_opensim_storage(osim_text(cols, "0\t30\t60\n0.1\t0\t0\n"), "mot", "f");
  REQUIRE(rec);
  REQUIRE(rec->arms.size() == 1);
  osim_check_q(osim_q(*rec, Side::Right, 0), {0, 30 * kOsimDeg, 0, -30 * kOsimDeg}, 0.06);
  CHECK(osim_q(*rec, Side::Right, 0)[3] == Approx(-30 * kOsimDeg).margin(1e-12));
  const Eigen::Matrix3d want = osim_about(-0.05889802, 0.0023, 0.99826136, 30 * kOsimDeg);
  CHECK((rec->arms[0].frames[0].rotation - want).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((rec->arms[0].frames[1].rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.0);
  REQUIRE(rec->notes.size() == 1);
  CHECK(rec->notes[0] ==
        "Arm26 is planar: shoulder adduction and axial rotation, absent from the file, taken as 0");
  CHECK(rec->arms[0].source == "Arm26: r_shoulder_elev, r_elbow_flex");
}

TEST_CASE("opensim storage: whitespace separation and the older datarows header", "[motion]") {
  const std::string text =
      "trial.mot\ndatacolumns 5\ndatarows 2\nrange 0 1\ninDegrees=yes\nendheader\n"
      "time   arm_flex_r  arm_add_r arm_rot_r elbow_flex_r\n"
      "0  40 0 0 90\r\n\n1 +1.5e1 0 0 90\n";
  auto rec = csef::motion::read_opensim_storage(text, "mot", "f");
  REQUIRE(rec);
  REQUIRE(rec->frame_count() == 2);
  osim_check_q(osim_q(*rec, Side::Right, 1), {0, 15 * kOsimDeg, 0, 0}, 1e-12);
}

TEST_CASE("opensim storage: an OpenSim 4 states file reads as the same coordinates by name",
          "[motion]") {
  // The states columns of both arms in OpenSim 4's order (each coordinate's value, then its
  // speed), between other joints' states and a muscle's; radians. The same numbers under plain
  // coordinate names must give bit-identical frames.
  const char* const coords[] = {"arm_flex_r", "arm_add_r", "arm_rot_r", "elbow_flex_r",
                                "arm_flex_l", "arm_add_l", "arm_rot_l", "elbow_flex_l"};
  const char* const joints[] = {"acromial_r", "acromial_r", "acromial_r", "elbow_r",
                                "acromial_l", "acromial_l", "acromial_l", "elbow_l"};
  std::string plain = "time\tlumbar_extension", states = "time\t/jointset/back/lumbar_extension/value";
  for (int k = 0; k < 8; ++k) {
    plain += std::string("\t") + coords[k] + "\tspeed_" + coords[k];
    states += std::string("\t/jointset/") + joints[k] + "/" + coords[k] + "/value\t/jointset/" +
              joints[k] + "/" + coords[k] + "/speed";
  }
  plain += "\tactivation";
  states += "\t/forceset/bic_r/activation";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  std::string rows;
  for (int i = 0; i < 20; ++i) {
    std::ostringstream r;
    r.precision(17);
    r << 0.01 * i << '\t' << angle(rng);
    for (int k = 0; k < 8; ++k) r << '\t' << (k % 4 == 3 ? 1.0 + 0.5 * angle(rng) : angle(rng)) << '\t' << angle(rng);
    r << "\t0.25\n";
    rows += r.str();
  }
  auto by_name = csef::motion::read_opensim_storage(osim_text(plain, rows, "no"), "sto", "f.sto");
  auto by_path = csef::motion::read_opensim_storage(osim_text(states, rows, "no"), "sto", "f.sto");
  REQUIRE(by_name);
  REQUIRE(by_path);
  REQUIRE(by_path->arms.size() == 2);
  REQUIRE(by_path->frame_count() == 20);
  for (std::size_t a = 0; a < 2; ++a) {
    CHECK(by_path->arms[a].side == by_name->arms[a].side);
    CHECK(by_path->arms[a].source == by_name->arms[a].source);
    for (std::size_t i = 0; i < 20; ++i) {
      CHECK(by_path->arms[a].frames[i].rotation == by_name->arms[a].frames[i].rotation);
      CHECK(by_path->arms[a].frames[i].elbow_flexion == by_name->arms[a].frames[i].elbow_flexion);
    }
  }
  CHECK(by_path->time_s == by_name->time_s);

  // Paths that name no coordinate's value are not read as one.
  for (const char* label :
       {"/jointset/arm_flex_r/value", "/jointset//arm_flex_r/value", "/jointset/a/b/arm_flex_r/value",
        "/forceset/acromial_r/arm_flex_r/value", "/jointset/acromial_r/arm_flex_r/speed",
        "/jointset/acromial_r/arm_flex_r/"}) {
    INFO(label);
    CHECK_THAT(osim_error(osim_text(std::string("time\t") + label + "\tarm_add_r\tarm_rot_r\telbow_flex_r",
                                    "0\t1\t2\t3\t4\n")),
               Catch::Matchers::Contains("no coordinate set of a known arm model"));
  }
  // One coordinate in two columns: refused, naming both.
  CHECK(osim_error(osim_text("time\tarm_flex_r\tarm_add_r\tarm_rot_r\telbow_flex_r\t"
                             "/jointset/acromial_r/arm_flex_r/value",
                             "0\t1\t2\t3\t4\t5\n")) ==
        "f.mot: line 5: coordinate 'arm_flex_r' is in two columns, 'arm_flex_r' and "
        "'/jointset/acromial_r/arm_flex_r/value'");
}

TEST_CASE("opensim storage: each malformed input is refused with its one line", "[motion]") {
  const std::string cols = "time\tarm_flex_r\tarm_add_r\tarm_rot_r\telbow_flex_r";
  CHECK(osim_error("") == "f.mot: empty input");
  CHECK(osim_error("trial\ninDegrees=yes\n" + cols + "\n0\t1\t2\t3\t4\n") ==
        "f.mot: no endheader line (the header must end with one)");
  CHECK(osim_error(osim_text("t\tarm_flex_r\tarm_add_r\tarm_rot_r\telbow_flex_r", "0\t1\t2\t3\t4\n")) ==
        "f.mot: line 5: the first column is 't', not time");
  CHECK(osim_error(osim_text(cols, "0\t1\t2\t3\t4\n0.1\t1\t2\t3\n")) ==
        "f.mot: line 7: 4 values, but the column line names 5 columns");
  CHECK(osim_error(osim_text(cols, "0\t1\tabc\t3\t4\n")) ==
        "f.mot: line 6: column 'arm_add_r': 'abc' is not a finite number");
  CHECK(osim_error(osim_text(cols, "0\t1\t2\tnan\t4\n")) ==
        "f.mot: line 6: column 'arm_rot_r': 'nan' is not a finite number");
  CHECK(osim_error(osim_text(cols, "0\tinf\t2\t3\t4\n")) ==
        "f.mot: line 6: column 'arm_flex_r': 'inf' is not a finite number");
  CHECK(osim_error(osim_text(cols, "0\t1\t2\t3\t4\n0.5\t1\t2\t3\t4\n0.25\t1\t2\t3\t4\n")) ==
        "f.mot: line 8: time 0.25 does not follow 0.5 (time must increase strictly)");
  CHECK(osim_error(osim_text(cols, "0\t1\t2\t3\t4\n0\t1\t2\t3\t4\n")) ==
        "f.mot: line 7: time 0 does not follow 0 (time must increase strictly)");
  CHECK(osim_error("trial\nnRows=3\nendheader\n" + cols + "\n0\t1\t2\t3\t4\n1\t1\t2\t3\t4\n") ==
        "f.mot: nRows is 3 but the table has 2 rows");
  CHECK(osim_error("trial\nnRows=1000000000000\nendheader\n" + cols + "\n0\t1\t2\t3\t4\n") ==
        "f.mot: line 2: nRows 1000000000000 exceeds the limit of 10000000 frames");
  CHECK(osim_error("trial\nnRows=1e12\nendheader\n" + cols + "\n") ==
        "f.mot: line 2: nRows '1e12' is not a count");
  CHECK(osim_error("trial\nnColumns=4\nendheader\n" + cols + "\n") ==
        "f.mot: line 4: nColumns is 4 but the line names 5 columns");
  CHECK(osim_error("trial\ninDegrees=maybe\nendheader\n" + cols + "\n") ==
        "f.mot: line 2: inDegrees is 'maybe', neither yes nor no");
  CHECK(osim_error(osim_text("time\thip_flexion_r\tknee_angle_r", "0\t1\t2\n")) ==
        "f.mot: line 5: no coordinate set of a known arm model; the columns of one of "
        "Holzbaur 2005 (elv_angle, shoulder_elv, shoulder_rot, elbow_flexion), "
        "Rajagopal 2015 / Hamner 2010 (arm_flex_r, arm_add_r, arm_rot_r, elbow_flex_r or "
        "arm_flex_l, arm_add_l, arm_rot_l, elbow_flex_l), Arm26 (r_shoulder_elev, r_elbow_flex) "
        "are needed");
  CHECK(osim_error("trial\nendheader\n\n") == "f.mot: no column-name line after endheader");
  auto fmt = csef::motion::read_opensim_storage(osim_text(cols, ""), "csv", "f.csv");
  REQUIRE_FALSE(fmt);
  CHECK(fmt.error() == "f.csv: the format must be mot or sto");
}

TEST_CASE("opensim storage: random and mutated bytes never crash the reader", "[motion]") {
  std::mt19937_64 rng(11);
  const std::string good = osim_text("time\tarm_flex_r\tarm_add_r\tarm_rot_r\telbow_flex_r",
                                     "0\t40\t0\t0\t90\n0.01\t41\t-1\t2\t91\n");
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string s = good;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % (s.size() + 1);
      switch (rng() % 3) {
        case 0:
          s.insert(at, 1, static_cast<char>(rng() % 256));
          break;
        case 1:
          if (at < s.size()) s.erase(at, 1);
          break;
        default:
          if (at < s.size()) s[at] = static_cast<char>(rng() % 256);
      }
    }
    auto r = csef::motion::read_opensim_storage(s, "mot", "f");
    if (r) {
      ++accepted;
      for (const auto& arm : r->arms) CHECK(arm.frames.size() == r->frame_count());
    } else {
      CHECK(r.error().find('\n') == std::string::npos);
    }
  }
  CHECK(accepted > 0);
}
