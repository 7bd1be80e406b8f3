// Config errors are one line naming the file, the key and the value.
#include <unistd.h>
#include <catch2/catch.hpp>

#include <numbers>
#include <string>

#include "cli_harness.hpp"
#include "csef/config/bake_config.hpp"
#include "csef/config/text_file.hpp"
#include "csef/fields/model_registry.hpp"

using namespace csef;
using csef::test::scratch_dir;
using csef::test::write_text;

namespace {
const std::string kGood =
    "[field]\nmodel = planar2\n[task]\nregion = ball\nq_opt = pi/4, -pi/3\nepsilon = 0.5\n"
    "weights = 1, 1\n[grid]\npoints = 11\n";

std::string config_error(const std::string& text) {
  const auto dir = scratch_dir("config");
  const std::string path = write_text(dir / "c.ini", text);
  auto c = config::load_bake_config(path);
  REQUIRE(!c.ok());
  return c.error().substr(path.size() + 2);  // strip "<path>: "
}
}  // namespace

TEST_CASE("config: the shipped configs load with the paper's parameters") {
  auto c2 = config::load_bake_config(test::source_path("configs/paper_2dof.ini"));
  REQUIRE(c2.ok());
  CHECK(c2->model == "planar2");
  CHECK(c2->csef.region.epsilon == 0.5);
  CHECK(c2->csef.region.center[0] == std::numbers::pi / 4);
  CHECK(c2->points == std::vector<int>{181, 181});
  CHECK(c2->text.find("[task]") != std::string::npos);
  auto c4 = config::load_bake_config(test::source_path("configs/upper_limb_4dof.ini"));
  REQUIRE(c4.ok());
  CHECK(c4->csef.weights[3] == 2.0);
  CHECK(c4->points.size() == 4);
}

TEST_CASE("config: a good minimal config, one count applies to every axis") {
  const auto dir = scratch_dir("config-good");
  auto c = config::load_bake_config(write_text(dir / "c.ini", kGood));
  REQUIRE(c.ok());
  CHECK(c->points == std::vector<int>{11, 11});
}

TEST_CASE("config: every bad input names the key and the value") {
  CHECK(config_error(kGood + "[grid]\nbogus = 1\n") == "unknown key 'grid.bogus'");
  CHECK(config_error("[nosuch]\nkey = 1\n") == "unknown key 'nosuch.key'");
  CHECK(config_error(kGood + "[task]\nepsilon = 0.2\n") ==
        "key 'task.epsilon' given more than once");
  std::string bad = kGood;
  bad.replace(bad.find("epsilon = 0.5"), 13, "epsilon = abc");
  CHECK(config_error(bad) == "task.epsilon = 'abc': not a number; must be in [0, 100] rad");
  bad = kGood;
  bad.replace(bad.find("weights = 1, 1"), 14, "weights = 1, 1, 1");
  CHECK(config_error(bad) == "task.weights = '1, 1, 1': 3 entries, model planar2 has 2 joints");
  bad = kGood;
  bad.replace(bad.find("weights = 1, 1"), 14, "weights = 1, -1");
  CHECK(config_error(bad) == "task.weights = '1, -1': entry 2 must be in (0, 1000]");
  bad = kGood;
  bad.replace(bad.find("model = planar2"), 15, "model = octopus");
  CHECK(config_error(bad) ==
        "field.model = 'octopus': unknown model (expected " + fields::model_names() + ")");
  bad = kGood;
  bad.replace(bad.find("points = 11"), 11, "points = 1");
  CHECK(config_error(bad) == "grid.points = '1': must be in [2, 1048576]");
  bad = kGood;
  bad.replace(bad.find("epsilon = 0.5\n"), 14, "");
  CHECK(config_error(bad) == "missing task.epsilon (a ball region needs its radius)");
  CHECK(config_error("[task]\nregion = ball\n") ==
        "missing field.model (" + fields::model_names() + ")");
  bad = kGood;
  bad.replace(bad.find("region = ball"), 13, "region = blob");
  CHECK(config_error(bad) ==
        "task.region = 'blob': unknown region (expected point, ball, box or assessor)");
  CHECK(config_error(kGood + "[subject]\narm = middle\n") ==
        "subject.arm = 'middle': expected right, left or both");
  CHECK(config_error(kGood + "[subject]\nlower = 0, 0\nupper = 1, -1\n") ==
        "subject.upper = '1, -1': joint 2 needs lower < upper");
  CHECK(config_error(kGood + "[field]\nsigned = perhaps\n") ==
        "field.signed = 'perhaps': 'perhaps' is not true or false");
}

TEST_CASE("config: a missing file is one line") {
  auto c = config::load_bake_config("/nonexistent/dir/c.ini");
  CHECK(c.error() == "/nonexistent/dir/c.ini: no such file");
}

// Boost.Program_options formats its messages by replacing placeholders such as %invalid_line%
// until none is left, so a quoted text holding one made the tool hang (found by fuzz_config).
// The alarm turns a regression into a failed case instead of a hung suite.
TEST_CASE("config: text that looks like a message placeholder is quoted, not expanded") {
  ::alarm(60);
  CHECK(config_error("[field]\nkind = csef\n%invalid_line%\n") ==
        "the options configuration file contains an invalid line '%25invalid_line%25'");
  // Before, a "%prefix%" line was reported as the invalid line ''.
  CHECK(config_error("%prefix%\n") ==
        "the options configuration file contains an invalid line '%25prefix%25'");
  CHECK(config_error(std::string(300, 'x') + "\n") ==
        "the options configuration file contains an invalid line '" + std::string(64, 'x') +
            "...'");
  const auto dir = scratch_dir("config-placeholder");
  const std::string path = write_text(dir / "entries.ini", "%canonical_option%\n");
  const auto entries = config::read_config_entries(path);
  REQUIRE(!entries.ok());
  CHECK(entries.error() == path +
                               ": the options configuration file contains an invalid line "
                               "'%25canonical_option%25'");
  const test::Run r = test::csef_run({"bake", "--%canonical_option%"});
  CHECK(r.code != 0);
  CHECK(r.err ==
        "csef bake: unrecognised option '--%25canonical_option%25' (see csef bake --help)\n");
  ::alarm(0);
}

// An error quotes the user's text, and a quoted control byte (an escape sequence, a bell, a
// carriage return) would garble or hide the line it is on: they are shown as \xNN, \t, \r.
TEST_CASE("config: control bytes in quoted text are shown escaped, cuts keep UTF-8 whole") {
  CHECK(config_error("[field]\nkind = csef\n\x1b[31mred\x07\n") ==
        "the options configuration file contains an invalid line '\\x1b[31mred\\x07'");
  // (A line's final \r is a CRLF line end and is dropped before this.)
  CHECK(config_error(kGood + "[field]\nsigned = yes\x7f\x01\r\n") ==
        "field.signed = 'yes\\x7f\\x01': 'yes\\x7f\\x01' is not true or false");
  CHECK(config::quote_for_error("a\tb\nc") == "'a\\tb\\nc'");
  CHECK(config::printable_for_error(std::string("\0z", 2)) == "\\x00z");
  CHECK(config::printable_for_error("r\xc3\xa9sum\xc3\xa9") ==
        "r\xc3\xa9sum\xc3\xa9");  // UTF-8 stays
  // "x" then 40 two-byte characters: byte 64 is the second byte of one, so the cut is at 63.
  std::string accents = "x";
  for (int i = 0; i < 40; ++i) accents += "\xc3\xa9";
  CHECK(config::cut_for_error(accents, 64) == 63);
  CHECK(config::quote_for_error(accents) == "'" + accents.substr(0, 63) + "...' (81 bytes)");
  CHECK(config::cut_for_error(std::string(70, '\x80'), 64) == 64);  // not UTF-8: cut as it is
  CHECK(config::cut_for_error("short", 64) == 5);
}
