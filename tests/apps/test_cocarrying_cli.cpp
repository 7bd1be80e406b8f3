// csef simulate with a co-carrying config: one trial end to end (logs of both arms, the
// Table II files), the shipped config parses, and bad co-carrying configs give one clear
// line and exit 2 without output.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <hdf5.h>
#include <hdf5_hl.h>

#include <Eigen/Geometry>

#include "cli_harness.hpp"
#include "csef/robot/panda_kinematics.hpp"
#include "csef/sim/panda_model.hpp"
#include "csef/study/cocarrying_config.hpp"
#include "csef/study/sim_config.hpp"
#include "hdf5_attribute.hpp"

using namespace csef;

namespace {
std::string cocarry_config(const std::filesystem::path& dir, const std::string& extra = "") {
  return test::write_text(dir / "co.ini",
                          "[simulation]\nscenario = cocarrying\ngrid_points = 7\nhold_time = 0.5\n"
                          "[subject.S1]\nfield = " +
                              test::source_path("configs/s1_carrying.ini") +
                              "\n[object.A]\nwidth = 0.4\ndepth = 0.35\n"
                              "[start.a]\ncenter = 0.35, 0, -0.25\n" +
                              extra);
}

// A dataset of doubles (all of it, row-major), or empty when it cannot be read.
std::vector<double> read_doubles(const std::string& path, const std::string& name) {
  std::vector<double> v;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return v;
  int rank = 0;
  hsize_t dims[2] = {1, 1};
  if (H5LTget_dataset_ndims(f, name.c_str(), &rank) >= 0 && rank >= 1 && rank <= 2 &&
      H5LTget_dataset_info(f, name.c_str(), dims, nullptr, nullptr) >= 0) {
    v.resize(static_cast<std::size_t>(dims[0] * (rank == 2 ? dims[1] : 1)));
    if (H5LTread_dataset_double(f, name.c_str(), v.data()) < 0) v.clear();
  }
  H5Fclose(f);
  return v;
}

// A double array attribute of `n` values (empty when missing or of another size).
std::vector<double> read_attribute(const std::string& path, const char* object, const char* name,
                                   std::size_t n) {
  std::vector<double> v(n);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return {};
  hsize_t dims = 0;
  H5T_class_t type_class;
  std::size_t type_size = 0;
  const bool ok = H5Aexists_by_name(f, object, name, H5P_DEFAULT) > 0 &&
                  H5LTget_attribute_info(f, object, name, &dims, &type_class, &type_size) >= 0 &&
                  dims == n && H5LTget_attribute_double(f, object, name, v.data()) >= 0;
  H5Fclose(f);
  return ok ? v : std::vector<double>{};
}

}  // namespace

TEST_CASE("csef simulate runs a one-trial co-carrying scenario", "[sim][cli][cocarrying]") {
  const auto dir = test::scratch_dir("cocarry_tiny");
  const test::Run r = test::csef_run(
      {"simulate", cocarry_config(dir), "--out", (dir / "out").string(), "--no-figures"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(std::filesystem::exists(dir / "out/trials/S1_A_a_csef.h5"));
  CHECK(std::filesystem::exists(dir / "out/trials/S1_A_a_ptp.h5"));
  // Two Pandas: both arms' logs are in the world frame.
  const std::string log = (dir / "out/trials/S1_A_a_csef.h5").string();
  CHECK(test::hdf5_string_attribute(log, "left", "frame") == "world");
  CHECK(test::hdf5_string_attribute(log, "right", "frame") == "world");
  CHECK(test::hdf5_string_attribute(log, "/", "frame") == "<missing>");
  CHECK(test::hdf5_string_attribute(log, "left/ee", "frame") == "world");
  CHECK(test::hdf5_string_attribute(log, "left/robot_q", "frame") == "joint space");
  // Each arm's logged end effector is FK of its logged joints (the closed-form DH kinematics,
  // not the simulation's KDL chain) through the base pose the log records, at every tick.
  for (const char* arm : {"left", "right"}) {
    INFO(arm);
    const std::string group = arm;
    const std::vector<double> q = read_doubles(log, group + "/robot_q");
    const std::vector<double> ee = read_doubles(log, group + "/ee");
    const std::vector<double> p = read_attribute(log, arm, "base_position", 3);
    const std::vector<double> o = read_attribute(log, arm, "base_orientation", 4);
    REQUIRE(p.size() == 3);
    REQUIRE(o.size() == 4);
    REQUIRE(!q.empty());
    REQUIRE(q.size() / 7 == ee.size() / 3);
    CHECK(std::abs(Eigen::Vector4d(o[0], o[1], o[2], o[3]).norm() - 1.0) < 1e-12);
    Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
    world_from_base.linear() = Eigen::Quaterniond(o[0], o[1], o[2], o[3]).toRotationMatrix();
    world_from_base.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    // The two robots stand apart: a base pose left out (identity) would not pass.
    CHECK(world_from_base.translation().norm() > 0.1);
    const Eigen::Isometry3d flange_to_ee = sim::PandaModelOptions::default_flange_to_ee();
    double worst = 0.0;
    for (std::size_t k = 0; k < q.size() / 7; ++k) {
      const robot::Vector7d qk = Eigen::Map<const robot::Vector7d>(&q[7 * k]);
      const Eigen::Vector3d fk = world_from_base * robot::panda_forward(qk, flange_to_ee).translation();
      worst = std::max(worst, (fk - Eigen::Map<const Eigen::Vector3d>(&ee[3 * k])).norm());
    }
    CHECK(worst < 1e-9);
  }
  std::ifstream csv(dir / "out/summary.csv");
  std::stringstream text;
  text << csv.rdbuf();
  CHECK(test::line_count(text.str()) == 5);  // header + two methods x two arms
  std::ifstream t2(dir / "out/table2.csv");
  std::stringstream t2text;
  t2text << t2.rdbuf();
  CHECK(test::line_count(t2text.str()) == 5);  // header + two methods x two arms
  CHECK(t2text.str().find("S1,csef,left") != std::string::npos);
  CHECK(std::filesystem::exists(dir / "out/table2.md"));
  CHECK(r.out.find("reduction, paper") != std::string::npos);
  // One trial per arm: no interval can be given, and the table says so.
  CHECK(r.out.find("| reduction, ours (%) | 95 % CI (%) | Wilcoxon p |") != std::string::npos);
  CHECK(r.out.find(" | - | - | ") != std::string::npos);
}

TEST_CASE("Shipped co-carrying config parses", "[sim][cli][cocarrying]") {
  const std::string path = test::source_path("configs/sim_cocarrying.ini");
  CHECK(study::is_cocarrying_config(path));
  auto c = study::load_cocarrying_config(path);
  INFO(c.error());
  REQUIRE(c.ok());
  CHECK(c->subjects.size() == 2);
  CHECK(c->objects.size() == 2);
  CHECK(c->starts.size() == 3);
}

TEST_CASE("Bad co-carrying configs: one line, exit 2, nothing written", "[sim][cli][cocarrying]") {
  const auto dir = test::scratch_dir("cocarry_bad");
  const std::pair<std::string, std::string> cases[] = {
      {"[object.B]\nwidht = 0.4\n", "unknown key 'object.B.widht' (an object has width"},
      {"[object.C]\nwidth = 0.01\n", "object.C.width = '0.01': must be in [0.05, 1.5] m"},
      {"[object.C]\nhuman_share = 1.5\n", "object.C.human_share = '1.5': must be in [0, 1]"},
      {"[start.b]\ncenter = 0.3, 0\n", "start.b.center = '0.3, 0': needs 3 comma-separated"},
      {"[robot]\nbase_right = 0, -0.25, 0\n", "the two Panda bases must be at least 0.2 m apart"},
      {"[human]\nstiffnes = 3\n", "unknown key 'human.stiffnes'"},
      {"[simulation]\nseed = 3\n", "unknown key 'simulation.seed'"},
      {"[start.far]\ncenter = 2, 0, 0\n", "start: the left hand cannot reach its handle"},
  };
  for (const auto& [extra, message] : cases) {
    const auto out = dir / "out";
    INFO(extra);
    test::check_refused(test::csef_run({"simulate", cocarry_config(dir, extra), "--out",
                                        out.string(), "--no-figures"}),
                        message, out);
  }
  // A single-arm bake config: co-carrying needs one field per arm.
  const std::string single = test::write_text(
      dir / "single.ini", "[simulation]\nscenario = cocarrying\n[subject.S1]\nfield = " +
                              test::source_path("configs/s1_guidance.ini") +
                              "\n[object.A]\nwidth = 0.4\n[start.a]\ncenter = 0.3, 0, -0.3\n");
  test::check_refused(test::csef_run({"simulate", single, "--out", (dir / "o2").string()}),
                      "co-carrying needs arm = both", dir / "o2");
}

TEST_CASE("The shared simulation keys read alike in both scenarios", "[sim][cli][cocarrying]") {
  const auto dir = test::scratch_dir("cocarry_shared_keys");
  const std::string guidance_head = "[simulation]\nscenario = guidance\n[subject.S1]\nfield = " +
                                    test::source_path("configs/s1_guidance.ini") +
                                    "\n[start.a]\nq = 0.4, 0.6, 0.2, -0.2\n";
  const std::string cocarrying_head =
      "[simulation]\nscenario = cocarrying\n[subject.S1]\nfield = " +
      test::source_path("configs/s1_carrying.ini") +
      "\n[object.A]\nwidth = 0.4\n[start.a]\ncenter = 0.35, 0, "
      "-0.25\n";
  // One bad value per shared key: the same line names the same fault in either config.
  const char* const bad_lines[] = {"[simulation]\ngrid_points = 4\n",
                                   "[simulation]\ngrid_points = 7.5\n",
                                   "[simulation]\nstart_delay = -1\n",
                                   "[simulation]\nhold_time = x\n",
                                   "[human]\nstiffness = -2\n",
                                   "[human]\ndamping = -1\n",
                                   "[human]\nadaptation_time = -1\n",
                                   "[human]\nreaction_delay = 3\n",
                                   "[human]\nstiffness_spread = 0.5\n",
                                   "[human]\nswivel = elbow\n",
                                   "[human]\nintent = plan\n",  // replaced: named in the line
                                   "[human]\nintent_time_constant = 0.3\n",
                                   "[human]\nseed = -1\n",
                                   "[grasp]\nstiffness = -1\n",
                                   "[grasp]\ndamping = -1\n",
                                   "[robot]\ntranslational_stiffness = 0\n",
                                   "[robot]\nrotational_stiffness = 0\n",
                                   "[robot]\nfilter = 2\n",
                                   "[robot]\nfilter = 0\n",
                                   "[robot]\nseed = 1, 2\n",
                                   "[plant]\nsubsteps = 0\n",
                                   "[plant]\nfriction = maybe\n",
                                   "[ptp]\nmax_hand_speed = 0\n",
                                   "[csef]\nstep = 0\n",
                                   "[csef]\nmax_joint_speed = -1\n"};
  for (const char* line : bad_lines) {
    const std::string g = test::write_text(dir / "g.ini", guidance_head + line);
    const std::string c = test::write_text(dir / "c.ini", cocarrying_head + line);
    auto guidance = study::load_sim_config(g);
    auto cocarrying = study::load_cocarrying_config(c);
    INFO(line);
    REQUIRE_FALSE(guidance.ok());
    REQUIRE_FALSE(cocarrying.ok());
    CHECK(guidance.error().substr(g.size()) == cocarrying.error().substr(c.size()));
  }
  // ... and a good value is taken by both.
  const std::string good =
      "[human]\nstiffness = 7\nswivel = head\nseed = 9\n[plant]\nsubsteps = 3\nfriction = false\n";
  auto guidance = study::load_sim_config(test::write_text(dir / "g.ini", guidance_head + good));
  auto cocarrying =
      study::load_cocarrying_config(test::write_text(dir / "c.ini", cocarrying_head + good));
  REQUIRE(guidance.ok());
  REQUIRE(cocarrying.ok());
  CHECK(guidance->population.stiffness == 7.0);
  CHECK(cocarrying->population.stiffness == 7.0);
  CHECK(guidance->population.seed == 9);
  CHECK(cocarrying->population.seed == 9);
  CHECK(guidance->base.plant.intent.swivel == csef::sim::SwivelCriterion::Head);
  CHECK(cocarrying->base.plant.plant.intent.swivel == csef::sim::SwivelCriterion::Head);
  CHECK(guidance->base.plant.substeps == 3);
  CHECK(cocarrying->base.plant.plant.substeps == 3);
  CHECK_FALSE(guidance->base.plant.friction);
  CHECK_FALSE(cocarrying->base.plant.plant.friction);
}

TEST_CASE("A co-carrying config whose every start lies in both arms' Omega is refused",
          "[sim][cli][cocarrying]") {
  const auto dir = test::scratch_dir("cocarrying_in_omega");
  // The carrying field with tau = 3.5: every posture of the task scores at most 3 (the
  // surrogate with force +1 saturates there), so Omega holds every start.
  std::ifstream in(test::source_path("configs/s1_carrying.ini"));
  std::stringstream text;
  text << in.rdbuf();
  std::string field = text.str();
  const std::size_t at = field.find("\ntau = 2.5\n");
  REQUIRE(at != std::string::npos);
  field.replace(at, 11, "\ntau = 3.5\n");
  const std::string field_path = test::write_text(dir / "field.ini", field);
  const std::string config = test::write_text(
      dir / "co.ini", "[simulation]\nscenario = cocarrying\ngrid_points = 7\n[subject.S1]\nfield = " +
                          field_path +
                          "\n[object.A]\nwidth = 0.4\ndepth = 0.35\n[start.a]\ncenter = 0.35, 0, "
                          "-0.25\n");
  const auto out = dir / "out";
  test::check_refused(test::csef_run({"simulate", config, "--out", out.string()}),
                      "co.ini: subject S1: every start is in Omega: f_e is zero and the trial "
                      "cannot test the field",
                      out);
}

namespace {
// summary.csv's rows as cells, without its wall_time_s column (what the wall clock decides).
std::vector<std::vector<std::string>> cocarry_summary_cells(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::size_t wall = std::string::npos;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (wall == std::string::npos)
      wall = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), "wall_time_s") - cells.begin());
    REQUIRE(wall < cells.size());
    cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(wall));
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

TEST_CASE("Co-carrying with robot.urdf = the shipped Panda URDF gives the same summary",
          "[sim][cli][cocarrying][urdf]") {
  const auto dir = test::scratch_dir("cocarry_urdf");
  std::filesystem::create_directories(dir / "dh");
  std::filesystem::create_directories(dir / "urdf");
  std::filesystem::copy_file(test::source_path("robot/urdf/panda.urdf"), dir / "urdf/panda.urdf");
  const test::Run dh = test::csef_run(
      {"simulate", cocarry_config(dir / "dh"), "--out", (dir / "dh/out").string(), "--no-figures"});
  const test::Run urdf =
      test::csef_run({"simulate", cocarry_config(dir / "urdf", "[robot]\nurdf = panda.urdf\n"), "--out",
                      (dir / "urdf/out").string(), "--no-figures"});
  INFO(dh.err << urdf.err);
  REQUIRE(dh.code == 0);
  REQUIRE(urdf.code == 0);
  // The two chains agree to about 1e-15 (tests/sim/test_urdf_robot.cpp); two robots over
  // 3 s of contact carry that into the summary's sixth digit at most (one rmse in one arm
  // printed 0.216456 against 0.216457): equal text, or numbers within 2e-5 of each other.
  const auto a = cocarry_summary_cells(dir / "dh/out/summary.csv");
  const auto b = cocarry_summary_cells(dir / "urdf/out/summary.csv");
  REQUIRE(a.size() > 2);
  REQUIRE(a.size() == b.size());
  for (std::size_t r = 0; r < a.size(); ++r) {
    REQUIRE(a[r].size() == b[r].size());
    for (std::size_t k = 0; k < a[r].size(); ++k) {
      if (a[r][k] == b[r][k]) continue;
      INFO("row " << r << " column " << a[0][k] << ": " << a[r][k] << " vs " << b[r][k]);
      const double x = std::stod(a[r][k]), y = std::stod(b[r][k]);
      CHECK(std::abs(x - y) <= 2e-5 * std::max(1.0, std::abs(x)));
    }
  }
  // A URDF that is not one: the key named, exit 2.
  const test::Run bad = test::csef_run({"simulate",
                                        cocarry_config(dir / "urdf", "[robot]\nurdf = co.ini\n"),
                                        "--out", (dir / "urdf/bad").string(), "--no-figures"});
  CHECK(bad.code == 2);
  CHECK(bad.err.find("robot.urdf") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "urdf/bad"));
}
