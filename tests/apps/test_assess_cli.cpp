// csef assess end to end: synthetic recordings of known postures reproduce csef score frame by
// frame (every RULA part, the surrogate to 1e-12), on both arms, from BVH and .mot; the field's
// value, gradient and improvement direction are the runtime's lookups; the shipped sample is
// what its generator writes; the files; every kind of bad input is one line, exit 2, nothing
// written.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "cli_harness.hpp"
#include "csef/fields/rula_score.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/study/assessment.hpp"
#include "sample_recording.hpp"
#include "synthetic_bvh.hpp"

using namespace csef;
using csef::test::csef_run;
using csef::test::scratch_dir;
using csef::test::source_path;
using csef::test::write_text;

namespace {

std::vector<Eigen::Vector4d> assess_postures(fields::Side side, std::size_t n, unsigned seed) {
  const fields::UpperLimb4 arm(fields::ArmSegments::from_height(1.75), side);
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector4d> qs(n);
  for (Eigen::Vector4d& q : qs)
    for (int j = 0; j < 4; ++j) {
      const double lo = j == 3 ? -1.3 : arm.info().lower[j];
      q[j] = std::uniform_real_distribution<double>(lo, arm.info().upper[j])(rng);
    }
  return qs;
}

// Every part of the frame's RULA equals the score of `q`, and the surrogate is within 1e-12.
void check_same_as_score(const study::ArmAssessment& a, std::size_t i, const Eigen::Vector4d& q) {
  const fields::UpperLimb4 arm(fields::ArmSegments::from_height(1.75), a.side);
  const auto s = fields::rula_score(arm, q);
  const auto g = fields::rula_surrogate(arm, q);
  REQUIRE(s);
  REQUIRE(g);
  const fields::RulaScore& r = a.rula[i];
  CHECK(r.upper_arm_position == s->upper_arm_position);
  CHECK(r.abducted == s->abducted);
  CHECK(r.across_midline == s->across_midline);
  CHECK(r.out_to_side == s->out_to_side);
  CHECK(r.upper_arm == s->upper_arm);
  CHECK(r.lower_arm == s->lower_arm);
  CHECK(r.score_a == s->score_a);
  CHECK(r.score_c == s->score_c);
  CHECK(std::abs(a.surrogate[i].value - g->value) < 1e-12);
  CHECK((a.surrogate[i].gradient - g->gradient).cwiseAbs().maxCoeff() < 1e-9);
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The CSV's rows as maps column -> text.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream r(line);
    for (const std::string& name : header) {
      std::string cell;
      std::getline(r, cell, ',');
      row[name] = cell;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("assess: a synthetic BVH of known postures reproduces csef score on both arms", "[assess]") {
  const auto dir = scratch_dir("assess-synthetic");
  const auto qr = assess_postures(fields::Side::Right, 400, 1);
  const auto ql = assess_postures(fields::Side::Left, 400, 2);
  csef::test::SyntheticBvhStyle style;
  style.orders = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  const fields::ArmSegments seg = fields::ArmSegments::from_height(1.75);
  const std::string path = write_text(dir / "known.bvh", csef::test::synthetic_bvh(qr, ql, seg.upper_arm, 0.25, style));
  study::AssessmentRequest request;
  request.recording = path;
  auto a = study::assess(request);
  REQUIRE(a);
  REQUIRE(a->arms.size() == 2);
  for (const study::ArmAssessment& arm : a->arms) {
    const auto& truth = arm.side == fields::Side::Right ? qr : ql;
    for (std::size_t i = 0; i < truth.size(); ++i) check_same_as_score(arm, i, truth[i]);
  }
  // The same through the tool: frames.csv's q (17 digits) graded by csef score.
  const auto r = csef_run({"assess", path, "--out", (dir / "out").string(), "--no-figures"});
  REQUIRE(r.code == 0);
  const auto rows = csv_rows(read_all(dir / "out" / "frames.csv"));
  REQUIRE(rows.size() == 800);
  for (std::size_t k = 0; k < rows.size(); k += 97) {
    const auto& row = rows[k];
    const std::string q = row.at("q1") + "," + row.at("q2") + "," + row.at("q3") + "," + row.at("q4");
    const auto s = csef_run({"score", "--q", q, "--arm", row.at("arm"), "--allow-outside-limits"});
    REQUIRE(s.code == 0);
    CHECK_THAT(s.out, Catch::Matchers::Contains("grand score " + row.at("rula") + " "));
    CHECK_THAT(s.out, Catch::Matchers::Contains("upper arm " + row.at("upper_arm") + " (position " +
                                                row.at("upper_arm_position")));
    CHECK_THAT(s.out, Catch::Matchers::Contains("lower arm " + row.at("lower_arm")));
    const Eigen::Vector4d qv(std::stod(row.at("q1")), std::stod(row.at("q2")), std::stod(row.at("q3")),
                             std::stod(row.at("q4")));
    const fields::UpperLimb4 limb(seg, row.at("arm") == "right" ? fields::Side::Right : fields::Side::Left);
    CHECK(std::abs(fields::rula_surrogate(limb, qv)->value - std::stod(row.at("surrogate"))) < 1e-12);
  }
}

TEST_CASE("assess: the shipped sample is its generator's and grades like csef score", "[assess]") {
  const std::string shipped = source_path("recordings/sample_reach.bvh");
  const std::string generated = csef::test::sample_recording_text();
  if (const char* target = std::getenv("CSEF_WRITE_SAMPLE")) write_text(target, generated);
  CHECK(read_all(shipped) == generated);
  const auto dir = scratch_dir("assess-sample");
  const auto r = csef_run({"assess", shipped, "--out", (dir / "out").string(), "--no-figures"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("## right arm (RightArm, RightForeArm, RightHand)"));
  const auto rows = csv_rows(read_all(dir / "out" / "frames.csv"));
  REQUIRE(rows.size() == 2 * 121);
  for (const auto& row : rows) {
    const Eigen::Vector4d q(std::stod(row.at("q1")), std::stod(row.at("q2")), std::stod(row.at("q3")),
                            std::stod(row.at("q4")));
    const fields::UpperLimb4 limb(fields::ArmSegments::from_height(1.75),
                                  row.at("arm") == "right" ? fields::Side::Right : fields::Side::Left);
    const auto s = fields::rula_score(limb, q);
    CHECK(std::to_string(s->score_c) == row.at("rula"));
    CHECK(std::abs(fields::rula_surrogate(limb, q)->value - std::stod(row.at("surrogate"))) < 1e-12);
  }
  // 6-digit angles in the file: the key postures come back to a few 1e-6 rad.
  CHECK(std::abs(std::stod(rows[0].at("q2")) - 5.0 * 3.14159265358979323846 / 180.0) < 2e-5);
}

namespace {
// A small bake config of the default subject's arm `arm` (kind csef on a 9-node grid, or tsef
// on 5 cm voxels), baked into dir / name.
std::string bake_small(const std::filesystem::path& dir, const std::string& name, const std::string& kind,
                       const std::string& arm, double height = 1.75) {
  std::ostringstream c;
  c << "[field]\nkind = " << kind << "\nmodel = upper_limb4\n[subject]\nheight = " << height
    << "\narm = " << arm << "\n[task]\nregion = point\nq_opt = 0, 0, 0, pi/6\nweights = 1, 1, 1, 2\n";
  if (kind == "tsef")
    c << "p0 = 0.1, -0.2, 1.3\n[grid]\nspacing = 0.05\n[output]\noctomap = false\n";
  else
    c << "[grid]\npoints = 9, 9, 9, 9\n";
  const std::string config = write_text(dir / (name + ".ini"), c.str());
  const std::string file = (dir / (name + ".h5")).string();
  const auto r = csef_run({"bake", config, "--out", file});
  INFO(r.err);
  REQUIRE(r.code == 0);
  return file;
}
}  // namespace

TEST_CASE("assess: a baked field's value, gradient and improvement are the runtime's lookups", "[assess]") {
  const auto dir = scratch_dir("assess-field");
  const auto q = assess_postures(fields::Side::Right, 60, 3);
  const std::string rec = write_text(dir / "r.bvh", csef::test::synthetic_bvh(q, q, 30, 25));
  for (const std::string kind : {"csef", "tsef"}) {
    INFO(kind);
    const std::string field = bake_small(dir, kind, kind, "right");
    study::AssessmentRequest request;
    request.recording = rec;
    request.field = field;
    auto a = study::assess(request);
    REQUIRE(a);
    REQUIRE(a->arms.size() == 1);  // the field's arm
    const study::ArmAssessment& arm = a->arms[0];
    CHECK(arm.side == fields::Side::Right);
    auto file = formats::read_field(field);
    REQUIRE(file);
    auto grid = formats::to_runtime_grid(*file);
    REQUIRE(grid);
    const fields::UpperLimb4 limb;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      Eigen::VectorXd x = kind == "csef" ? Eigen::VectorXd(arm.track.q[i])
                                         : Eigen::VectorXd(Eigen::Vector3d(0.1, -0.2, 1.3) + limb.fk(arm.track.q[i]));
      double v = 0;
      Eigen::VectorXd g(x.size());
      const runtime::Status s = grid->sample(x.data(), &v, g.data());
      CHECK(arm.field_status[i] == s);
      CHECK(arm.field_value[i] == v);
      CHECK(arm.field_gradient[i] == g);
      if (g.norm() > 0) CHECK((arm.improvement[i] + g / g.norm()).norm() < 1e-15);
      inside += s == runtime::Status::Ok;
    }
    CHECK(inside > 30);
    // The files say the same: frames.csv has the field's columns, assessment.h5 the group.
    const auto out = dir / ("out-" + kind);
    const auto r = csef_run({"assess", rec, "--field", field, "--out", out.string(), "--no-figures"});
    INFO(r.err);
    REQUIRE(r.code == 0);
    const auto rows = csv_rows(read_all(out / "frames.csv"));
    REQUIRE(rows.size() == q.size());
    CHECK(std::stod(rows[7].at("field_value")) == arm.field_value[7]);
    CHECK(rows[7].count(kind == "csef" ? "improve_q4" : "improve_z") == 1);
    CHECK_THAT(read_all(out / "summary.md"), Catch::Matchers::Contains("Field (" + kind + "): mean"));
  }
}

TEST_CASE("assess: bad input is one line with exit 2 and nothing written", "[assess]") {
  const auto dir = scratch_dir("assess-bad");
  const auto q = assess_postures(fields::Side::Right, 5, 4);
  const std::string rec = write_text(dir / "r.bvh", csef::test::synthetic_bvh(q, q, 30, 25));
  const std::string left_field = bake_small(dir, "left", "csef", "left");
  const std::string tall_field = bake_small(dir, "tall", "csef", "right", 1.9);
  const std::string mot = write_text(dir / "arm26.mot",
                                     "arm26\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
                                     "time\tr_shoulder_elev\tr_elbow_flex\n0\t10\t80\n0.01\t12\t82\n");
  const auto out = (dir / "out").string();
  struct Bad {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {{"assess", (dir / "none.bvh").string(), "--out", out}, "none.bvh: no such file"},
      {{"assess", dir.string(), "--out", out}, "is a directory, not a regular file"},
      {{"assess", "/dev/zero", "--out", out}, "is a device, not a regular file"},
      {{"assess", write_text(dir / "r.txt", "x"), "--out", out}, "unknown recording format '.txt'"},
      {{"assess", write_text(dir / "t.bvh", "HIERARCHY\nROOT Hips\n{\n"), "--out", out}, "the file ends in the hierarchy"},
      {{"assess", rec, "--joint", "right_elbow=X", "--out", out}, "--joint 'right_elbow=X': unknown joint 'right_elbow'"},
      {{"assess", rec, "--joint", "RightArm", "--out", out}, "expected KEY=NAME"},
      {{"assess", rec, "--arm", "middle", "--out", out}, "--arm 'middle': expected right, left or both"},
      {{"assess", rec, "--field", left_field, "--arm", "right", "--out", out}, "a field of the left arm; it cannot grade the right arm"},
      {{"assess", rec, "--field", tall_field, "--out", out}, "baked for segments"},
      {{"assess", rec, "--field", rec, "--out", out}, "r.bvh"},
      {{"assess", mot, "--arm", "left", "--out", out}, "no left arm (it has: right)"},
      {{"assess", rec, "--subject", source_path("configs/paper_2dof.ini"), "--out", out}, "graded on the upper_limb4 arm"},
      {{"assess", rec, "--out", "/dev/null"}, "/dev/null"},
  };
  for (const Bad& b : bad) {
    const auto r = csef_run(b.args);
    INFO(b.args[1] << " -> " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Matchers::StartsWith("csef assess: "));
    CHECK_THAT(r.err, Catch::Matchers::Contains(b.message));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(out));
  }
  // The .mot file's one arm grades, with its note.
  const auto r = csef_run({"assess", mot, "--out", out, "--no-figures"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("note: Arm26 is planar"));
}
