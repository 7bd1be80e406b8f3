// Assessor-based tasks end to end: every shipped subject x task config bakes (one field per
// arm for co-carrying) and verifies against the brute-force distance to its region; config
// errors of the assessor keys; `csef score` on postures worked by hand.
#include <catch2/catch.hpp>

#include "cli_harness.hpp"
#include "csef/cli/bake_config.hpp"
#include "csef/formats/hdf5_io.hpp"

using namespace csef;
using csef::test::csef_run;
using csef::test::light_config;
using csef::test::line_count;
using csef::test::scratch_dir;
using csef::test::source_path;
using csef::test::write_text;

namespace {

void bake_and_verify_subject(const std::string& subject) {
  const auto dir = scratch_dir("configs-" + subject);
  for (const std::string task : {"guidance", "drilling", "carrying"}) {
    const std::string name = subject + "_" + task;
    const std::string out = (dir / (name + ".h5")).string();
    // Under sanitizers 13^4 nodes instead of 25^4 (docs/benchmarks.md, "CI time").
    const std::string config =
        light_config("configs/" + name + ".ini", dir, "points", "13, 13, 13, 13");
    auto bake = csef_run({"bake", config, "--out", out, "-q"});
    INFO(name << ": " << bake.err);
    REQUIRE(bake.code == 0);
    std::vector<std::string> files;
    if (task == "carrying") {
      files = {(dir / (name + "_right.h5")).string(), (dir / (name + "_left.h5")).string()};
      CHECK(line_count(bake.out) == 2);
    } else {
      files = {out};
    }
    for (const auto& f : files) {
      auto file = formats::read_field(f);
      REQUIRE(file.ok());
      // The bake records subject and task.
      auto subj = file->find_attribute("subject");
      auto tsk = file->find_attribute("task");
      REQUIRE(subj != nullptr);
      REQUIRE(tsk != nullptr);
      CHECK(std::get<std::string>(subj->value) == "S" + subject.substr(1));
      CHECK(std::get<std::string>(tsk->value).find(task == "carrying" ? "co-carrying" : task) !=
            std::string::npos);
      auto verify = csef_run({"verify", f, "--samples", "400"});
      INFO(f << ": " << verify.out << verify.err);
      CHECK(verify.code == 0);
      CHECK(verify.out.find("brute-force distance to the assessor's region") != std::string::npos);
    }
    if (task == "carrying") {
      // Joint-space fields of the mirrored left arm equal the right arm's: RULA scores the
      // mirror posture the same; the files differ in their arm attribute.
      auto r = formats::read_field(files[0]), l = formats::read_field(files[1]);
      CHECK(r->value.data == l->value.data);
      CHECK(std::get<std::string>(l->find_attribute("arm")->value) == "left");
    }
  }
}

}  // namespace

TEST_CASE("subject S1: guidance, drilling and co-carrying bake and verify") {
  bake_and_verify_subject("s1");
}
TEST_CASE("subject S2: guidance, drilling and co-carrying bake and verify") {
  bake_and_verify_subject("s2");
}
TEST_CASE("subject S3: guidance, drilling and co-carrying bake and verify") {
  bake_and_verify_subject("s3");
}

TEST_CASE("assessor configs: every bad input names the file, key and value") {
  const auto dir = scratch_dir("assessor-config");
  const std::string base =
      "[field]\nmodel = upper_limb4\n[task]\nregion = assessor\ntau = 2.5\n[grid]\npoints = 5\n";
  auto error_of = [&](const std::string& text) {
    const std::string path = write_text(dir / "c.ini", text);
    auto c = cli::load_bake_config(path);
    REQUIRE(!c.ok());
    return c.error().substr(path.size() + 2);
  };
  REQUIRE(cli::load_bake_config(write_text(dir / "ok.ini", base)).ok());
  std::string bad = base;
  bad.replace(bad.find("tau = 2.5"), 9, "tau = 3");
  CHECK(error_of(bad).find("task.tau = '3': must not be a whole number") == 0);
  bad = base;
  bad.replace(bad.find("tau = 2.5"), 9, "tau = 9.5");
  CHECK(error_of(bad) == "task.tau = '9.5': must be in [1, 7]");
  bad = base;
  bad.replace(bad.find("tau = 2.5\n"), 10, "");
  CHECK(error_of(bad) == "missing task.tau (the score threshold of the assessor's region)");
  CHECK(error_of(base + "[assessor]\nwrist = 9\n") == "assessor.wrist = '9': '9' is out of range [1, 4]");
  CHECK(error_of(base + "[assessor]\nshoulder_raised = sometimes\n") ==
        "assessor.shoulder_raised = 'sometimes': 'sometimes' is not true or false");
  CHECK(error_of(base + "[task]\nassessor = reba\n") == "task.assessor = 'reba': unknown assessor (expected rula)");
  CHECK(error_of("[field]\nmodel = upper_limb4\n[task]\nregion = point\nq_opt = 0,0,0,0\ntau = 2.5\n") ==
        "task.tau = '2.5': only used with task.region = assessor or task.q_opt = assessor");
  CHECK(error_of("[field]\nmodel = planar2\n[task]\nregion = assessor\ntau = 2.5\n") ==
        "field.model = 'planar2': the RULA assessor scores the 4-DoF upper limb only (use upper_limb4)");
  CHECK(error_of("[field]\nmodel = planar2\n[subject]\narm = both\n[task]\npreset = paper\n") ==
        "subject.arm = 'both': both arms need model upper_limb4");
  CHECK(error_of(base + "[task]\ntargets = 1, 2\n") ==
        "task.targets = '1, 2': 2 numbers, need 3 per target point (m)");
}

TEST_CASE("q_opt from the assessor: a point region at the surrogate's minimum") {
  const auto dir = scratch_dir("assessor-qopt");
  const std::string cfg = write_text(dir / "c.ini",
      "[field]\nmodel = upper_limb4\n[task]\nregion = point\nq_opt = assessor\n[grid]\npoints = 9\n");
  const std::string out = (dir / "f.h5").string();
  REQUIRE(csef_run({"bake", cfg, "--out", out, "-q"}).code == 0);
  auto f = formats::read_field(out);
  REQUIRE(f.ok());
  const auto q = std::get<std::vector<double>>(f->find_attribute("q_opt")->value);
  // The default subject's RULA optimum: arm hanging, elbow near 80 deg (docs/assessment.md).
  CHECK(q[0] == Approx(0).margin(1e-6));
  CHECK(q[1] == Approx(0).margin(1e-6));
  CHECK(q[3] == Approx(-0.1745).margin(2e-3));
  CHECK(std::get<std::string>(f->find_attribute("q_opt_source")->value) == "assessor");
  CHECK(csef_run({"verify", out, "--samples", "500"}).code == 0);
}

TEST_CASE("csef score: worked postures and bad input") {
  // 30 deg flexion, elbow 80 deg: upper arm 2, lower arm 1, table A 2, grand 2 (RULA table A, docs/conventions.md).
  auto r = csef_run({"score", "--q", "0, pi/6, 0, -pi/18"});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("upper arm 2 (position 2)") != std::string::npos);
  CHECK(r.out.find("lower arm 1") != std::string::npos);
  CHECK(r.out.find("grand score 2 (acceptable)") != std::string::npos);
  CHECK(r.out.find("surrogate S = ") != std::string::npos);
  // Arm raised to 100 deg: band 4, elbow straight (0 deg flexion): lower arm 2.
  r = csef_run({"score", "--q", "0, 100*pi/180, 0, -pi/2"});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("upper arm 4") != std::string::npos);
  CHECK(r.out.find("lower arm 2") != std::string::npos);
  // With a subject config: its segments and [assessor] inputs apply.
  r = csef_run({"score", "--q", "0,0,0,0", "--subject", source_path("configs/s3_drilling.ini")});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("L1 0.36 m, L2 0.37 m") != std::string::npos);
  CHECK(r.out.find("wrist/arm 3") != std::string::npos);  // A 1 + muscle use 1 + force 1
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"score"}, {"score", "--q", "1,2,3"}, {"score", "--q", "a,b,c,d"},
           {"score", "--q", "0,0,0,0", "--model", "planar2"},
           {"score", "--q", "0,0,0,0", "--arm", "middle"},
           {"score", "--q", "0,0,0,0", "--subject", "/nonexistent.ini"}}) {
    auto e = csef_run(args);
    INFO(e.err);
    CHECK(e.code == 2);
    CHECK(line_count(e.err) == 1);
  }
}
