// csef simulate: a one-trial scenario end to end (logs, summary), the shipped configs parse,
// and bad configs give one clear line and exit 2 without output.
#include <catch2/catch.hpp>

#include "cli_harness.hpp"
#include "csef/study/sim_config.hpp"
#include "hdf5_attribute.hpp"

using namespace csef;

namespace {
std::string tiny_config(const std::filesystem::path& dir, const std::string& extra = "") {
  return test::write_text(dir / "sim.ini",
                          "[simulation]\nscenario = guidance\ngrid_points = 9\n"
                          "[subject.S1]\nfield = " +
                              test::source_path("configs/s1_guidance.ini") +
                              "\n[start.a]\nq = 0.4, 0.6, 0.2, -0.2\n" + extra);
}
}  // namespace

TEST_CASE("csef simulate runs a one-trial guidance scenario", "[sim][cli]") {
  const auto dir = test::scratch_dir("simulate_tiny");
  // Relative field paths resolve against the config's folder; an absolute one is kept.
  const test::Run r = test::csef_run(
      {"simulate", tiny_config(dir), "--out", (dir / "out").string(), "--no-figures"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(std::filesystem::exists(dir / "out/trials/S1_a_csef.h5"));
  CHECK(std::filesystem::exists(dir / "out/trials/S1_a_ptp.h5"));
  // One Panda: its base frame is the log's frame.
  const std::string log = (dir / "out/trials/S1_a_csef.h5").string();
  CHECK(test::hdf5_string_attribute(log, "/", "frame") == "robot base");
  CHECK(test::hdf5_string_attribute(log, "/", "method") == "csef");
  std::ifstream csv(dir / "out/summary.csv");
  std::stringstream text;
  text << csv.rdbuf();
  CHECK(test::line_count(text.str()) == 3);  // header + two methods
  CHECK(r.out.find("reduction vs PTP") != std::string::npos);
}

TEST_CASE("csef simulate runs the online mode beside PTP", "[sim][cli]") {
  const auto dir = test::scratch_dir("simulate_online");
  const test::Run r = test::csef_run(
      {"simulate", tiny_config(dir, "[simulation]\nmethods = online, ptp\n[online]\ntimeout = 1\n"),
       "--out", (dir / "out").string(), "--no-figures"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(std::filesystem::exists(dir / "out/trials/S1_a_csef_online.h5"));
  CHECK(std::filesystem::exists(dir / "out/trials/S1_a_ptp.h5"));
  CHECK_FALSE(std::filesystem::exists(dir / "out/trials/S1_a_csef.h5"));
  CHECK(r.out.find("| score online | score PTP | reduction vs PTP (%) |") != std::string::npos);
}

TEST_CASE("Shipped simulation configs parse", "[sim][cli]") {
  for (const char* name :
       {"configs/sim_guidance.ini", "configs/sim_drilling.ini", "configs/sim_guidance_2dof.ini"}) {
    auto c = study::load_sim_config(test::source_path(name));
    INFO(c.error());
    REQUIRE(c.ok());
    CHECK(c->subjects.size() == 3);
    CHECK(c->starts.size() == 3);
  }
}

TEST_CASE("Bad simulation configs: one line, exit 2, nothing written", "[sim][cli]") {
  const auto dir = test::scratch_dir("simulate_bad");
  const std::pair<std::string, std::string> cases[] = {
      {"[human]\nstiffnes = 3\n", "unknown key 'human.stiffnes'"},
      {"[grasp]\nstiffness = -1\n", "grasp.stiffness = '-1': must be in [0, 100000] N/m"},
      {"[robot]\nseed = 1, 2\n", "robot.seed = '1, 2': needs 7 comma-separated numbers"},
      {"[robot]\nfilter = 2\n", "robot.filter = '2': must be in (0, 1]"},
      {"[simulation]\nmethods = csef, walk\n", "expected csef, ptp, online"},
      {"[human]\nmodel = planar2\n", "needs a kind = csef, model = planar2 bake config"},
      {"[subject.S1]\nheight = 1.7\n", "only with human.model = planar2"},
      {"[simulation]\ntiming = fast\n",
       "simulation.timing = 'fast': expected duration, hand_speed or planner"},
      {"[simulation]\nmotion_time = 0\n", "simulation.motion_time = '0': must be in (0, 30] s"},
  };
  for (const auto& [extra, message] : cases) {
    const auto out = dir / "out";
    test::check_refused(
        test::csef_run({"simulate", tiny_config(dir, extra), "--out", out.string()}), message, out);
  }
  const test::Run missing = test::csef_run({"simulate", (dir / "none.ini").string(), "--out", "x"});
  CHECK(missing.code == 2);
  CHECK(missing.err.find("none.ini: no such file") != std::string::npos);
  // A directory (like a FIFO or a device) is refused by name, never read.
  const test::Run directory = test::csef_run({"simulate", dir.string(), "--out", "x"});
  CHECK(directory.code == 2);
  CHECK(test::line_count(directory.err) == 1);
  CHECK(directory.err.find("not a regular file") != std::string::npos);
}

TEST_CASE("A config whose every start lies in Omega is refused before anything is written",
          "[sim][cli]") {
  const auto dir = test::scratch_dir("simulate_in_omega");
  // RULA's optimum for guidance (surrogate 1, inside Omega = {S <= 1.5}) as the only start.
  const std::string config = test::write_text(
      dir / "sim.ini", "[simulation]\nscenario = guidance\ngrid_points = 25\n[subject.S1]\nfield = " +
                           test::source_path("configs/s1_guidance.ini") +
                           "\n[start.a]\nq = 0, 0, 0, -0.1745\n");
  const auto out = dir / "out";
  test::check_refused(test::csef_run({"simulate", config, "--out", out.string()}),
                      "sim.ini: subject S1: every start is in Omega: f_e is zero and the trial "
                      "cannot test the field",
                      out);
}
