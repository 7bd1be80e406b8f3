// The `csef` subcommands end to end: bake -> inspect -> query -> verify on the shipped
// configs, and one clear line plus a non-zero exit for every kind of bad input.
#include <sys/wait.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "cli_harness.hpp"
#include "csef/fields/presets.hpp"
#include "csef/formats/hdf5_io.hpp"

using namespace csef;
using csef::test::csef_run;
using csef::test::line_count;
using csef::test::scratch_dir;
using csef::test::source_path;
using csef::test::write_text;

TEST_CASE("bake, inspect, query and verify the paper's 2-DoF config") {
  const auto dir = scratch_dir("pipeline-2dof");
  const std::string file = (dir / "paper_2dof.h5").string();
  auto bake = csef_run({"bake", source_path("configs/paper_2dof.ini"), "--out", file, "--quiet"});
  INFO(bake.err);
  REQUIRE(bake.code == 0);
  CHECK(bake.out.find("32761 nodes") != std::string::npos);

  auto inspect = csef_run({"inspect", file});
  REQUIRE(inspect.code == 0);
  for (const char* s : {"kind      csef", "q1", "spacing 0.0349066", "rad", "inside Omega",
                        "compression ratio", "region = ball", "epsilon = 0.5", "task = paper-2dof-example",
                        "config_text = (", "tool_version"})
    CHECK(inspect.out.find(s) != std::string::npos);

  // Query: on a node the value is the analytic one; outside the grid the status says so.
  auto query = csef_run({"query", file}, "0,0\n# a comment\n\n10,0\nnan,0\n");
  REQUIRE(query.code == 0);
  std::istringstream lines(query.out);
  std::string l1, l2, l3;
  std::getline(lines, l1);
  std::getline(lines, l2);
  std::getline(lines, l3);
  CHECK(line_count(query.out) == 3);
  const double r = std::hypot(std::numbers::pi / 4, std::numbers::pi / 3) - 0.5;
  CHECK(std::stod(l1.substr(0, l1.find(','))) == Approx(r).epsilon(1e-6));
  CHECK(l1.substr(l1.rfind(',') + 1) == "ok");
  CHECK(l2.substr(l2.rfind(',') + 1) == "out_of_bounds");
  CHECK(l3.substr(l3.rfind(',') + 1) == "invalid_input");
  CHECK(l3.find("nan") == std::string::npos);

  auto hermite = csef_run({"query", file, "--interpolation", "hermite"}, "0.1,0.2\n");
  CHECK(hermite.code == 0);
  CHECK(hermite.out.find(",ok") != std::string::npos);

  auto verify = csef_run({"verify", file, "--samples", "5000"});
  INFO(verify.out << verify.err);
  CHECK(verify.code == 0);
  CHECK(verify.out.find("PASS") != std::string::npos);
  // An impossible tolerance fails the check with exit 1.
  auto strict = csef_run({"verify", file, "--samples", "2000", "--tolerance", "1e-9"});
  CHECK(strict.code == 1);
  CHECK(strict.out.find("FAIL") != std::string::npos);
}

TEST_CASE("bake and verify the default 4-DoF upper-limb config, 1 and 2 threads identical") {
  const auto dir = scratch_dir("pipeline-4dof");
  const std::string a = (dir / "a.h5").string(), b = (dir / "b.h5").string();
  const std::string config = source_path("configs/upper_limb_4dof.ini");
  REQUIRE(csef_run({"bake", config, "--out", a, "--threads", "1", "-q"}).code == 0);
  REQUIRE(csef_run({"bake", config, "--out", b, "--threads", "2", "-q"}).code == 0);
  auto fa = formats::read_field(a), fb = formats::read_field(b);
  REQUIRE(fa.ok());
  REQUIRE(fb.ok());
  CHECK(fa->value.data == fb->value.data);
  CHECK(fa->gradient->data == fb->gradient->data);
  auto verify = csef_run({"verify", a, "--samples", "5000"});
  INFO(verify.out << verify.err);
  CHECK(verify.code == 0);
}

TEST_CASE("bad arguments: one line naming the culprit, non-zero exit") {
  const auto dir = scratch_dir("bad-args");
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::string good = source_path("configs/paper_2dof.ini");
  const std::string junk = write_text(dir / "junk.h5", "this is not HDF5\n");
  const std::vector<Case> cases = {
      {{"frobnicate"}, "csef: unknown command 'frobnicate'"},
      {{"bake"}, "csef bake: the option '--config' is required but missing"},
      {{"bake", good, "--bogus"}, "csef bake: unrecognised option '--bogus'"},
      {{"bake", good, "--threads", "zero"}, "csef bake: --threads: 'zero' is not a whole number"},
      {{"bake", good, "--max-memory", "lots"}, "csef bake: --max-memory: 'lots' is not a byte count"},
      {{"bake", (dir / "missing.ini").string()}, "missing.ini: no such file"},
      {{"bake", good, "--out", (dir / "x.h5").string(), "--max-memory", "1K", "-q"},
       "max_memory allows 1.0 KiB"},
      {{"bake", good, "--out", "/nonexistent-dir/x.h5", "-q"}, "/nonexistent-dir"},
      {{"inspect", (dir / "missing.h5").string()}, "missing.h5"},
      {{"inspect", junk}, "junk.h5"},
      {{"query", junk}, "junk.h5"},
      {{"verify", junk}, "junk.h5"},
      {{"verify", junk, "--samples", "-3"}, "csef verify: --samples: '-3' is out of range"},
      {{"query", junk, "--interpolation", "cubic"}, "csef query: --interpolation 'cubic' is not linear or hermite"},
  };
  for (const auto& c : cases) {
    auto r = csef_run(c.args);
    INFO(c.args[0] << " -> " << r.err);
    CHECK(r.code == 2);
    CHECK(line_count(r.err) == 1);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK(r.out.empty());
  }
  // A refused bake writes nothing.
  CHECK(!std::filesystem::exists(dir / "x.h5"));
}

TEST_CASE("query: bad point lines are named by line number") {
  const auto dir = scratch_dir("bad-query");
  const std::string file = (dir / "f.h5").string();
  REQUIRE(csef_run({"bake", source_path("configs/paper_2dof.ini"), "--out", file, "-q"}).code == 0);
  auto r = csef_run({"query", file}, "0,0\n1,2,3\n");
  CHECK(r.code == 2);
  CHECK(r.err == "csef query: stdin line 2: 3 coordinates, the field has 2\n");
  r = csef_run({"query", file}, "0,zero\n");
  CHECK(r.err == "csef query: stdin line 1: 'zero' is not a number\n");
  r = csef_run({"query", file, "--points", (dir / "none.csv").string()});
  CHECK(r.code == 2);
  CHECK(r.err.find("none.csv: no such file") != std::string::npos);
}

TEST_CASE("query: a header line picks the field's axis columns, so the tool's own CSVs go in") {
  const auto dir = scratch_dir("query-header");
  const std::string file = (dir / "f.h5").string();
  REQUIRE(csef_run({"bake", source_path("configs/paper_2dof.ini"), "--out", file, "-q"}).code == 0);
  // A slice's CSV (columns q1, q2, value, g_q1, g_q2, status) queried back gives its values.
  const std::string slice = (dir / "s.csv").string();
  REQUIRE(csef_run({"slice", file, "--csv", slice, "--pixels", "8"}).code == 0);
  auto r = csef_run({"query", file, "--points", slice});
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::ifstream slice_file(slice);
  std::stringstream rows, answers(r.out);
  rows << slice_file.rdbuf();
  std::string row, answer;
  std::getline(rows, row);  // the header
  int n = 0;
  while (std::getline(rows, row) && std::getline(answers, answer)) {
    const auto cell = [](const std::string& s, int i) {
      std::stringstream ss(s);
      std::string c;
      for (int k = 0; k <= i; ++k) std::getline(ss, c, ',');
      return std::stod(c);
    };
    CHECK(cell(answer, 0) == Approx(cell(row, 2)).epsilon(1e-5).margin(1e-5));  // 6 digits in the CSV
    ++n;
  }
  CHECK(n == 64);
  // Columns in any order, among others; a header without an axis is one line naming it.
  r = csef_run({"query", file}, "t,q2,x,q1\n0,0.5,9,0.25\n");
  CHECK(r.code == 0);
  const auto direct = csef_run({"query", file}, "0.25,0.5\n");
  CHECK(r.out == direct.out);
  r = csef_run({"query", file}, "t,q1\n0,1\n");
  CHECK(r.code == 2);
  CHECK(r.err == "csef query: stdin line 1: header names no column 'q2' (columns: t, q1)\n");
  r = csef_run({"query", file}, "q1,q2\n0.1,ok\n");
  CHECK(r.code == 2);
  CHECK(r.err == "csef query: stdin line 2: column 2: 'ok' is not a number\n");
}

TEST_CASE("help: every command prints its usage with --help") {
  for (const char* cmd : {"bake", "inspect", "query", "verify", "slice", "score", "plan",
                          "experiment", "simulate"}) {
    auto r = csef_run({cmd, "--help"});
    CHECK(r.code == 0);
    CHECK(r.out.find(std::string("usage: csef ") + cmd) != std::string::npos);
  }
  auto top = csef_run({"--help"});
  CHECK(top.code == 0);
  CHECK(top.out.find("commands:") != std::string::npos);
}

TEST_CASE("version: csef --version prints the version of project()") {
  auto r = csef_run({"--version"});
  REQUIRE(r.code == 0);
  CHECK(r.out == std::string("csef ") + CSEF_PROJECT_VERSION + "\n");
}

// HDF5 1.10 loses part of a damaged object header it fails to load, and its own shutdown at
// exit then printed "HDF5: infinite loop closing library" and a line of interface names after
// csef's error. The tool skips that shutdown (formats::skip_hdf5_shutdown_at_exit). The file
// is an input of the fuzz_hdf5 run that does this; only a separate process shows the exit.
TEST_CASE("a damaged object header gives one line from inspect and verify, nothing at exit") {
  const std::string exe = std::string(CSEF_BINARY_DIR) + "/apps/csef";
  const std::string file = source_path("tests/apps/data/damaged_object_header.h5");
  const auto dir = scratch_dir("damaged-header");
  // Under LeakSanitizer the loss inside HDF5 is reported at exit; fuzz/lsan.supp names it.
  const std::string env =
      "LSAN_OPTIONS=suppressions=" + source_path("fuzz/lsan.supp") + ":print_suppressions=0 ";
  for (const std::string cmd : {"inspect", "verify"}) {
    const std::string log = (dir / (cmd + ".err")).string();
    const int status = std::system(
        (env + exe + " " + cmd + " '" + file + "' > /dev/null 2> '" + log + "'").c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == cli::kExitBadInput);
    std::ifstream in(log);
    const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    INFO(err);
    CHECK(line_count(err) == 1);
    CHECK(err.rfind("csef " + cmd + ": " + file + ": ", 0) == 0);
  }
}
