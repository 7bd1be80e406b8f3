// csef simulate with a co-carrying config: one trial end to end (logs of both arms, the
// Table II files), the shipped config parses, and bad co-carrying configs give one clear
// line and exit 2 without output.
#include <catch2/catch.hpp>

#include "cli_harness.hpp"
#include "csef/cli/cocarrying_config.hpp"
#include "csef/cli/sim_config.hpp"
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
}

TEST_CASE("Shipped co-carrying config parses", "[sim][cli][cocarrying]") {
  const std::string path = test::source_path("configs/sim_cocarrying.ini");
  CHECK(cli::is_cocarrying_config(path));
  auto c = cli::load_cocarrying_config(path);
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
      {"[object.C]\nwidth = 0.01\n", "object.C.width = '0.01': must be >= 0.05"},
      {"[object.C]\nhuman_share = 1.5\n", "object.C.human_share = '1.5': must be <= 1"},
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
                                   "[human]\nintent_time_constant = -1\n",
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
    auto guidance = cli::load_sim_config(g);
    auto cocarrying = cli::load_cocarrying_config(c);
    INFO(line);
    REQUIRE_FALSE(guidance.ok());
    REQUIRE_FALSE(cocarrying.ok());
    CHECK(guidance.error().substr(g.size()) == cocarrying.error().substr(c.size()));
  }
  // ... and a good value is taken by both.
  const std::string good = "[human]\nstiffness = 7\n[plant]\nsubsteps = 3\nfriction = false\n";
  auto guidance = cli::load_sim_config(test::write_text(dir / "g.ini", guidance_head + good));
  auto cocarrying =
      cli::load_cocarrying_config(test::write_text(dir / "c.ini", cocarrying_head + good));
  REQUIRE(guidance.ok());
  REQUIRE(cocarrying.ok());
  CHECK(guidance->base.human.stiffness == 7.0);
  CHECK(cocarrying->base.human.stiffness == 7.0);
  CHECK(guidance->base.plant.substeps == 3);
  CHECK(cocarrying->base.plant.plant.substeps == 3);
  CHECK_FALSE(guidance->base.plant.friction);
  CHECK_FALSE(cocarrying->base.plant.plant.friction);
}
