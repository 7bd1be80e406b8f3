// Assessor-based tasks end to end: every shipped subject x task config bakes (one field per
// arm for co-carrying), is a distance field (1-Lipschitz on every node pair within two
// cells, never above the distance to the inside nodes) and verifies against the
// brute-force distance to its region; the node of a former spurious pit; config errors of
// the assessor keys; `csef score` on postures worked by hand.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "cli_harness.hpp"
#include "csef/baker/distance_transform.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/config/bake_config.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/attributes.hpp"
#include "csef/metadata/csef_file.hpp"
#include "csef/verify/region_verify.hpp"

using namespace csef;
using csef::test::csef_run;
using csef::test::light_config;
using csef::test::line_count;
using csef::test::scratch_dir;
using csef::test::source_path;
using csef::test::write_text;

namespace {

// At every node of a baked assessor field: never above the distance to the nearest node
// inside Omega (the region re-sampled from the file's metadata, its distance by the exact
// squared transform of the inside nodes). The Lipschitz property on every pair within two
// cells is csef verify's (checked below from its report).
void check_below_inside_node_distance(const formats::FieldFile& file) {
  const auto w = metadata::numbers_attribute(file, metadata::kWeights);
  const auto tau = metadata::numbers_attribute(file, metadata::kTau);
  const auto arm = metadata::arm_from_file(file);
  const auto rula = metadata::rula_options_from_file(file);
  REQUIRE(w.ok());
  REQUIRE(tau.ok());
  REQUIRE(arm.ok());
  REQUIRE(rula.ok());
  const auto* ul4 = std::get_if<fields::UpperLimb4>(&arm.value());
  REQUIRE(ul4 != nullptr);
  std::vector<runtime::Axis> axes;
  for (const auto& a : file.axes) axes.push_back(a.axis);
  const baker::GridSpec grid{axes};
  std::vector<double> mask(grid.node_count());
  fields::JointVector q(4);
  for (std::uint64_t i = 0; i < mask.size(); ++i) {
    grid.node(i, q.data());
    mask[i] = fields::rula_level(*ul4, rula.value(), tau->front(), q) <= 0 ? 0.0 : INFINITY;
  }
  auto snapped = baker::squared_distance_transform(grid, mask, w.value(), 0);
  REQUIRE(snapped.ok());
  std::uint64_t above = 0;
  for (std::uint64_t i = 0; i < mask.size(); ++i)
    above += !(file.value.data[i] <= std::sqrt(snapped.value()[i]) * (1 + 6e-8));
  CHECK(above == 0);
}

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
      check_below_inside_node_distance(file.value());
      auto verify = csef_run({"verify", f, "--samples", "400"});
      INFO(f << ": " << verify.out << verify.err);
      CHECK(verify.code == 0);
      CHECK(verify.out.find("brute-force distance to the assessor's region") != std::string::npos);
      CHECK(verify.out.find("Lipschitz (weighted, node pairs within two cells): 0 of ") !=
            std::string::npos);
      CHECK(verify.out.find("0 beyond float rounding, 0 above the distance to the inside nodes") !=
            std::string::npos);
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

TEST_CASE("s1_drilling: the node of a former spurious pit holds its distance") {
  // q = (0.611, 0.625, 1.353, -0.371) scores 3.99 (tau 3.5), far from Omega; the sub-cell
  // correction once gave it 0.018 while its neighbour one q1-cell away had 0.437. Needs the shipped
  // 25^4 grid, whose node it is.
  if (csef::test::kSanitized) return;
  const auto dir = scratch_dir("assessor-pit");
  const std::string out = (dir / "s1_drilling.h5").string();
  REQUIRE(csef_run({"bake", source_path("configs/s1_drilling.ini"), "--out", out, "-q"}).code == 0);
  auto file = formats::read_field(out);
  REQUIRE(file.ok());
  const std::array<double, 4> q = {0.611, 0.625, 1.353, -0.371};
  // The posture is a node (to the printed digits).
  std::uint64_t node = 0;
  for (int k = 0; k < 4; ++k) {
    const runtime::Axis& a = file->axes[static_cast<std::size_t>(k)].axis;
    const double i = std::round((q[static_cast<std::size_t>(k)] - a.min) / a.spacing());
    CHECK(std::abs(a.node(static_cast<int>(i)) - q[static_cast<std::size_t>(k)]) < 1e-3);
    node = node * static_cast<std::uint64_t>(a.count) + static_cast<std::uint64_t>(i);
  }
  // Independently: the surrogate at 2000 random postures within 0.25 (weighted) of q is
  // above tau, so the true distance there is at least about 0.25.
  const auto arm = metadata::arm_from_file(file.value());
  const auto rula = metadata::rula_options_from_file(file.value());
  REQUIRE(arm.ok());
  REQUIRE(rula.ok());
  const auto* ul4 = std::get_if<fields::UpperLimb4>(&arm.value());
  REQUIRE(ul4 != nullptr);
  const std::array<double, 4> w = {1, 1, 1, 2};
  std::mt19937_64 rng(10);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> u(0, 1);
  for (int s = 0; s < 2000; ++s) {
    fields::JointVector p(4), dir4(4);
    for (int k = 0; k < 4; ++k) dir4[k] = gauss(rng);
    dir4 *= 0.25 * std::pow(u(rng), 0.25) / dir4.norm();
    for (int k = 0; k < 4; ++k)
      p[k] = q[static_cast<std::size_t>(k)] + dir4[k] / w[static_cast<std::size_t>(k)];
    REQUIRE(fields::rula_level(*ul4, rula.value(), 3.5, p) > 0.0);
  }
  const double f = file->value.data[node];
  INFO("f_e at the node: " << f);
  CHECK(f > 0.25);
}

TEST_CASE(
    "verify_assessor_field: a pit fails the set and Lipschitz checks, and no infinite tolerance "
    "passes") {
  const auto dir = scratch_dir("assessor-verify");
  const std::string cfg = write_text(dir / "c.ini",
                                     "[field]\nmodel = upper_limb4\n[task]\nregion = assessor\n"
                                     "tau = 3.5\nweights = 1, 1, 1, 2\n[grid]\npoints = 9\n");
  const std::string out = (dir / "f.h5").string();
  REQUIRE(csef_run({"bake", cfg, "--out", out, "-q"}).code == 0);
  auto file = formats::read_field(out);
  REQUIRE(file.ok());
  verify::RegionVerifyOptions o;
  o.nodes = 300;
  auto good = verify::verify_assessor_field(file.value(), o);
  REQUIRE(good.ok());
  CHECK(good->passed);
  CHECK(good->lipschitz.violations == 0);
  CHECK(good->set_mismatch == 0);
  CHECK(std::isfinite(good->bound_above));
  CHECK(good->bound_below <= good->a_max);

  // A pit: the largest value halved. Its neighbours now differ from it by more than their
  // distance, the worst pair holds it, and it is no longer the distance to the set.
  auto& v = file->value.data;
  const auto it = std::max_element(v.begin(), v.end());
  const auto pit = static_cast<std::uint64_t>(it - v.begin());
  *it *= 0.5f;
  o.nodes = 20000;  // enough random nodes (with replacement) to draw the pit among 6561
  auto bad = verify::verify_assessor_field(file.value(), o);
  REQUIRE(bad.ok());
  CHECK_FALSE(bad->passed);
  CHECK(bad->lipschitz.violations > 0);
  CHECK((bad->lipschitz.worst_a == pit || bad->lipschitz.worst_b == pit));
  CHECK(bad->set_mismatch > 0);
  *it *= 2.0f;

  for (double t : {INFINITY, NAN}) {
    o.tolerance = t;
    auto r = verify::verify_assessor_field(file.value(), o);
    REQUIRE(r.ok());
    CHECK_FALSE(r->passed);
  }

  // The signed mode: minus the distance to the sampled complement inside, sqrt 2-Lipschitz
  // across the boundary (docs/distance_transform.md); it verifies the same way.
  const std::string signed_cfg =
      write_text(dir / "s.ini",
                 "[field]\nmodel = upper_limb4\nsigned = true\n[task]\nregion = assessor\n"
                 "tau = 3.5\nweights = 1, 1, 1, 2\n[grid]\npoints = 9\n");
  const std::string signed_out = (dir / "s.h5").string();
  REQUIRE(csef_run({"bake", signed_cfg, "--out", signed_out, "-q"}).code == 0);
  auto signed_file = formats::read_field(signed_out);
  REQUIRE(signed_file.ok());
  CHECK(*std::min_element(signed_file->value.data.begin(), signed_file->value.data.end()) < 0);
  o.tolerance = -1;
  o.nodes = 2000;
  auto s = verify::verify_assessor_field(signed_file.value(), o);
  REQUIRE(s.ok());
  CHECK(s->passed);
  CHECK(s->lipschitz.violations == 0);
  CHECK(s->set_mismatch == 0);
  CHECK(s->above_inside_nodes == 0);
}

TEST_CASE("assessor configs: every bad input names the file, key and value") {
  const auto dir = scratch_dir("assessor-config");
  const std::string base =
      "[field]\nmodel = upper_limb4\n[task]\nregion = assessor\ntau = 2.5\n[grid]\npoints = 5\n";
  auto error_of = [&](const std::string& text) {
    const std::string path = write_text(dir / "c.ini", text);
    auto c = config::load_bake_config(path);
    REQUIRE(!c.ok());
    return c.error().substr(path.size() + 2);
  };
  REQUIRE(config::load_bake_config(write_text(dir / "ok.ini", base)).ok());
  std::string bad = base;
  bad.replace(bad.find("tau = 2.5"), 9, "tau = 3");
  CHECK(error_of(bad).find("task.tau = '3': must not be a whole number") == 0);
  bad = base;
  bad.replace(bad.find("tau = 2.5"), 9, "tau = 9.5");
  CHECK(error_of(bad) == "task.tau = '9.5': must be in (1, 7)");
  bad = base;
  bad.replace(bad.find("tau = 2.5\n"), 10, "");
  CHECK(error_of(bad) == "missing task.tau (the score threshold of the assessor's region)");
  CHECK(error_of(base + "[assessor]\nwrist = 9\n") ==
        "assessor.wrist = '9': must be in [1, 4]");
  CHECK(error_of(base + "[assessor]\nshoulder_raised = sometimes\n") ==
        "assessor.shoulder_raised = 'sometimes': 'sometimes' is not true or false");
  CHECK(error_of(base + "[task]\nassessor = reba\n") ==
        "task.assessor = 'reba': unknown assessor (expected rula)");
  CHECK(error_of(
            "[field]\nmodel = upper_limb4\n[task]\nregion = point\nq_opt = 0,0,0,0\ntau = 2.5\n") ==
        "task.tau = '2.5': only used with task.region = assessor or task.q_opt = assessor");
  CHECK(error_of("[field]\nmodel = planar2\n[task]\nregion = assessor\ntau = 2.5\n") ==
        "field.model = 'planar2': the RULA assessor scores the 4-DoF upper limb only (use "
        "upper_limb4)");
  CHECK(error_of("[field]\nmodel = planar2\n[subject]\narm = both\n[task]\npreset = paper\n") ==
        "subject.arm = 'both': both arms need model upper_limb4");
  CHECK(error_of(base + "[task]\ntargets = 1, 2\n") ==
        "task.targets = '1, 2': 2 numbers, need 3 per target point (m)");
}

TEST_CASE("q_opt from the assessor: a point region at the surrogate's minimum") {
  const auto dir = scratch_dir("assessor-qopt");
  const std::string cfg = write_text(dir / "c.ini",
                                     "[field]\nmodel = upper_limb4\n[task]\nregion = point\nq_opt "
                                     "= assessor\n[grid]\npoints = 9\n");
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
  // 30 deg flexion, elbow 80 deg: upper arm 2, lower arm 1, table A 2, grand 2 (RULA table A,
  // docs/conventions.md).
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
  // A posture outside the joint limits has no grade: one line naming the joint, exit 2.
  r = csef_run({"score", "--q", "0,100,0,0"});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.rfind("csef score: --q: joint 2 (q2) = 100 rad is outside its limits [", 0) == 0);
  CHECK(line_count(r.err) == 1);
  CHECK(r.err.find("(--allow-outside-limits grades it)") != std::string::npos);
  r = csef_run({"score", "--q", "0,100,0,0", "--allow-outside-limits"});
  CHECK(r.code == 0);
  CHECK(r.out.find("grand score") != std::string::npos);
  CHECK(r.out.find("note      --q: joint 2 (q2) = 100 rad is outside its limits [") !=
        std::string::npos);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"score"},
           {"score", "--q", "1,2,3"},
           {"score", "--q", "a,b,c,d"},
           {"score", "--q", "0,0,0,0", "--model", "planar2"},
           {"score", "--q", "0,0,0,0", "--arm", "middle"},
           {"score", "--q", "0,0,0,0", "--subject", "/nonexistent.ini"}}) {
    auto e = csef_run(args);
    INFO(e.err);
    CHECK(e.code == 2);
    CHECK(line_count(e.err) == 1);
  }
}
