// Every numeric key of every config kind (the tables of csef/config/key_spec.hpp and
// csef/study/*_config.hpp) walked with hostile values set into a valid shipped config and
// loaded through the library's loader: a value outside the documented range is one line that
// names the key, its value and its range; a value inside it is accepted. Plus the cases of
// issue 22's "config values without an upper bound" and the docs' tables.
//
// GCC 12 at -O1 (the sanitizer build) reports -Wmaybe-uninitialized inside libstdc++'s
// <regex> instantiations (a false positive in std::function's move, GCC bug 105562), which
// -Werror would make an error: off for this file, the only one that uses <regex>.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "cli_harness.hpp"
#include "csef/config/bake_config.hpp"
#include "csef/config/key_spec.hpp"
#include "csef/study/experiment_config.hpp"
#if CSEF_HAVE_SIM
#include "csef/study/cocarrying_config.hpp"
#include "csef/study/sim_config.hpp"
#endif

namespace {

namespace fs = std::filesystem;
using csef::config::KeySpec;
using csef::config::KeyType;

// A config kind: its table, its shipped configs and its loader ("" when the file loads).
struct ConfigKind {
  std::string name;
  std::span<const KeySpec> table;
  std::vector<std::string> configs;
  std::function<std::string(const std::string&)> load;
};

template <class R>
std::string error_of(const R& r) {
  return r ? std::string() : r.error();
}

std::vector<ConfigKind> kinds() {
  std::vector<ConfigKind> k;
  k.push_back({"bake",
               csef::config::bake_config_key_specs(),
               {"paper_2dof.ini", "paper_2dof_tsef.ini", "upper_limb_4dof.ini",
                "upper_limb_4dof_tsef.ini", "s1_guidance.ini", "s2_guidance.ini", "s1_carrying.ini",
                "table1_4dof_tsef.ini", "box_2dof.ini"},
               [](const std::string& p) { return error_of(csef::config::load_bake_config(p)); }});
  k.push_back(
      {"experiment",
       csef::study::experiment_config_key_specs(),
       {"table1_2dof.ini", "table1_4dof.ini"},
       [](const std::string& p) { return error_of(csef::study::load_experiment_config(p)); }});
#if CSEF_HAVE_SIM
  k.push_back({"simulation",
               csef::study::sim_config_key_specs(),
               {"sim_guidance.ini", "sim_drilling.ini", "sim_guidance_2dof.ini"},
               [](const std::string& p) { return error_of(csef::study::load_sim_config(p)); }});
  k.push_back(
      {"co-carrying",
       csef::study::cocarrying_config_key_specs(),
       {"sim_cocarrying.ini"},
       [](const std::string& p) { return error_of(csef::study::load_cocarrying_config(p)); }});
#endif
  return k;
}

// The shipped configs copied into a scratch folder (the configs name each other by relative
// paths), plus box_2dof.ini: paper_2dof.ini with a box region, the one region no shipped
// config has (the box corners' keys are checked there).
fs::path config_copy() {
  static const fs::path dir = [] {
    // A folder per process: CTest runs this file's cases as parallel processes, and each
    // would otherwise clear the folder under the others.
    const fs::path d = csef::test::scratch_dir("config_ranges_" + std::to_string(::getpid()));
    for (const auto& e : fs::directory_iterator(csef::test::source_path("configs")))
      if (e.path().extension() == ".ini") fs::copy_file(e.path(), d / e.path().filename());
    std::ifstream in(d / "paper_2dof.ini");
    std::stringstream text;
    text << in.rdbuf();
    std::string box =
        std::regex_replace(text.str(), std::regex("\nregion = ball"), "\nregion = box");
    box = std::regex_replace(box, std::regex("\n(q_opt|epsilon) = [^\n]*"), "");
    box = std::regex_replace(box, std::regex("\nregion = box"),
                             "\nregion = box\nbox_lower = 0.5, -1.5\nbox_upper = 1, -0.5");
    csef::test::write_text(d / "box_2dof.ini", box);
    return d;
  }();
  return dir;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first NAME of the [kind.NAME] sections of `text`, or "".
std::string first_name(const std::string& text, const std::string& kind) {
  std::smatch m;
  if (std::regex_search(text, m, std::regex("\\[" + kind + "\\.([^\\].]+)\\]"))) return m[1];
  return "";
}

// `key` ("section.name"; a pattern's "*" resolved against `text`) in `text`; "" when the
// config has no section of that kind.
std::string concrete_key(const std::string& text, std::string key) {
  const std::size_t star = key.find('*');
  if (star == std::string::npos) return key;
  const std::string name = first_name(text, key.substr(0, star - 1));
  return name.empty() ? "" : key.replace(star, 1, name);
}

// The value of key in text, or nullopt.
std::optional<std::string> value_of(const std::string& text, const std::string& key) {
  const std::size_t dot = key.rfind('.');
  const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
  std::istringstream in(text);
  std::string line, current;
  const std::regex entry("\\s*" + name + "\\s*=\\s*([^#]*?)\\s*(#.*)?");
  std::smatch m;
  while (std::getline(in, line)) {
    if (!line.empty() && line.front() == '[')
      current = line.substr(1, line.find(']') - 1);
    else if (current == section && std::regex_match(line, m, entry))
      return m[1].str();
  }
  return std::nullopt;
}

// text with `key = value` (replacing the key's line, or added to its section).
std::string with_value(const std::string& text, const std::string& key, const std::string& value) {
  const std::size_t dot = key.rfind('.');
  const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
  std::istringstream in(text);
  std::string line, current, out;
  bool done = false;
  const std::regex entry("\\s*" + name + "\\s*=.*");
  while (std::getline(in, line)) {
    if (!line.empty() && line.front() == '[') {
      current = line.substr(1, line.find(']') - 1);
      out += line + "\n";
      if (current == section && !done) out += name + " = " + value + "\n", done = true;
      continue;
    }
    if (current == section && std::regex_match(line, entry)) continue;  // the old value
    out += line + "\n";
  }
  if (!done) out += "[" + section + "]\n" + name + " = " + value + "\n";
  return out;
}

bool is_list(const KeySpec& s) {
  return s.type == KeyType::RealList || s.type == KeyType::IntegerList;
}
bool is_integer(const KeySpec& s) {
  return s.type == KeyType::Integer || s.type == KeyType::IntegerList;
}

// Whether `text` is a number inside spec's documented range, judged here independently of
// the library: a plain decimal (the hostile values are), whole for an integer key.
bool inside(const KeySpec& s, const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return false;
  if (is_integer(s) && (v != std::floor(v) || text.find_first_of(".eE") != std::string::npos))
    return false;
  if (s.has_sentinel && v == s.sentinel) return true;
  return (s.lo_open ? v > s.lo : v >= s.lo) && (s.hi_open ? v < s.hi : v <= s.hi);
}

// A value inside the range for a key no host config has: a little above lo (not a whole
// number for a real key: task.tau refuses whole scores).
std::string probe(const KeySpec& s) {
  const double v = s.lo + 0.37 * (std::min(s.hi, s.lo + 10.0) - s.lo);
  std::ostringstream o;
  if (is_integer(s))
    o << static_cast<long long>(std::ceil(v));
  else
    o << v;
  return o.str();
}

// The value written for `hostile`: the whole value of a scalar key, the first entry of a list
// key's value (the host's own list, so that its length stays right).
std::string with_entry(const std::string& list, const std::string& hostile) {
  const std::size_t comma = list.find(',');
  return comma == std::string::npos ? hostile : hostile + list.substr(comma);
}

struct Host {
  std::string file, text, key, value;
};

// The first config of the kind that takes the key with an in-range value.
std::optional<Host> host_for(const ConfigKind& kind, const KeySpec& s) {
  for (const std::string& file : kind.configs) {
    const std::string text = read_text(config_copy() / file);
    const std::string key = concrete_key(text, std::string(s.key));
    if (key.empty()) continue;
    std::optional<std::string> v = value_of(text, key);
    // A list's length is the host's; robot.seed, which no shipped config sets: the Panda's
    // ready pose, the default.
    if (!v && s.key == "robot.seed") v = "0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4";
    if (!v && is_list(s)) continue;
    const std::string value = v ? *v : probe(s);
    const std::string path = (config_copy() / ("probe_" + file)).string();
    csef::test::write_text(path, with_value(text, key, value));
    if (kind.load(path).empty()) return Host{file, text, key, value};
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("every numeric key of every config kind refuses values outside its documented range",
          "[config][ranges]") {
  const std::vector<std::string> hostile = {"nan",   "inf",    "-inf", "-0",
                                            "1e308", "-1e308", "-2.5", ""};
  std::size_t loads = 0, refused_inside = 0;
  for (const ConfigKind& kind : kinds()) {
    REQUIRE_FALSE(kind.table.empty());
    for (const KeySpec& s : kind.table) {
      INFO(kind.name << " config, key " << s.key);
      const std::optional<Host> host = host_for(kind, s);
      REQUIRE(host);  // some shipped config takes the key
      for (const std::string& h : hostile) {
        const std::string value = is_list(s) ? with_entry(host->value, h) : h;
        INFO(host->file << ": " << host->key << " = '" << value << "'");
        const std::string path = (config_copy() / ("walk_" + host->file)).string();
        csef::test::write_text(path, with_value(host->text, host->key, value));
        const std::string err = kind.load(path);
        ++loads;
        if (inside(s, h)) {
          // Inside the range: accepted, unless a rule between keys refuses it (a box's upper
          // corner below its lower one), by a line that names the key and no range.
          if (!err.empty()) {
            ++refused_inside;
            CHECK(err.find('\n') == std::string::npos);
            INFO(err);
            CHECK(err.find(host->key + " = '") != std::string::npos);
            CHECK(err.find("must be in") == std::string::npos);
          }
          continue;
        }
        CHECK(err.find('\n') == std::string::npos);
        CHECK(err.rfind(path + ": " + host->key + " = '", 0) == 0);
        CHECK(err.find("must be in " + csef::config::range_text(s)) != std::string::npos);
      }
    }
  }
  CHECK(loads > 8 * 100);              // every kind's keys were walked
  CHECK(refused_inside < loads / 50);  // the rules between keys are the exception
}

TEST_CASE("the range text names both ends, the unit and a sentinel", "[config][ranges]") {
  using csef::config::closed, csef::config::open_lo, csef::config::open_hi;
  CHECK(range_text(closed("a", KeyType::Real, 0.5, 2.5, "m")) == "[0.5, 2.5] m");
  CHECK(range_text(open_lo(closed("a", KeyType::RealList, 0, 1000, ""))) == "(0, 1000]");
  CHECK(range_text(open_hi(closed("a", KeyType::Real, 0, 90, "deg"))) == "[0, 90) deg");
  CHECK(range_text(closed("a", KeyType::Integer, 0, 4611686018427387904.0, "")) ==
        "[0, 4611686018427387904]");
  const KeySpec w = csef::config::with_sentinel(closed("a", KeyType::Real, 0.05, 0.5, "m"), -1.0,
                                                "from the height");
  CHECK(range_text(w) == "[0.05, 0.5] m, or -1 (from the height)");
  CHECK(in_range(w, -1.0));
  CHECK_FALSE(in_range(w, -0.5));
  CHECK(csef::config::check_real(w, "-0").error() ==
        "must be in [0.05, 0.5] m, or -1 (from the height)");
  CHECK(csef::config::check_real(w, "nan").error() ==
        "not a finite number; must be in [0.05, 0.5] m, or -1 (from the height)");
  const KeySpec l = closed("l", KeyType::RealList, -10, 10, "rad");
  CHECK(csef::config::check_real_list(l, "1, x").error() ==
        "entry 2 is not a number; must be in [-10, 10] rad");
  CHECK(csef::config::check_real_list(l, "1,,2").error() ==
        "entry 2 is empty; must be in [-10, 10] rad");
  CHECK(csef::config::check_real_list(l, "1, 11").error() == "entry 2 must be in [-10, 10] rad");
  CHECK(csef::config::check_integer(closed("i", KeyType::Integer, 1, 4, ""), "2.5").error() ==
        "not a whole number; must be in [1, 4]");
  const std::vector<double> pi = csef::config::check_real_list(l, "pi/2, -0").value();
  CHECK(pi[0] == Approx(1.5707963267948966));
  CHECK_FALSE(std::signbit(pi[1]));  // -0 is read as 0
}

TEST_CASE("a key its table does not list gets a spec that refuses every value", "[config][ranges]") {
  const auto table = csef::config::bake_config_key_specs();
  const KeySpec& height = csef::config::key_spec_or_refusal(table, "subject.height");
  CHECK(&height == csef::config::find_key_spec(table, "subject.height"));
  CHECK(csef::config::check_real(height, "1.75").value() == 1.75);
  const KeySpec& missing = csef::config::key_spec_or_refusal(table, "subject.no_such_key");
  CHECK(csef::config::find_key_spec(table, "subject.no_such_key") == nullptr);
  for (const char* v : {"0", "1", "0.5", "-1", "1e300"}) {
    INFO(v);
    CHECK_FALSE(in_range(missing, std::stod(v)));
    CHECK_FALSE(csef::config::check_real(missing, v));
  }
  CHECK(&csef::config::key_spec_or_refusal({}, "a") == &missing);  // one refusal for every table
}

TEST_CASE("every key of every table has its row in docs/configs.md", "[config][ranges][docs]") {
  const std::string docs = read_text(csef::test::source_path("docs/configs.md"));
  for (const ConfigKind& kind : kinds())
    for (const KeySpec& s : kind.table) {
      const std::string row = "| `" + std::string(s.key) + "` | " + range_text(s) + " |";
      INFO(kind.name << " config: docs/configs.md lacks the row " << row);
      CHECK(docs.find(row) != std::string::npos);
    }
}

// Issue 22, "config values without an upper bound": the campaign's three cases.
TEST_CASE("config values without an upper bound: a 1e308 shoulder half width is refused",
          "[config][ranges][hardening]") {
  const fs::path dir = config_copy();
  const std::string cfg = (dir / "shoulder_1e308.ini").string();
  csef::test::write_text(
      cfg, with_value(read_text(dir / "s1_guidance.ini"), "assessor.shoulder_half_width", "1e308"));
  const csef::test::Run r = csef::test::csef_run({"bake", cfg, "--out", (dir / "sw.h5").string()});
  CHECK(r.code == 2);
  CHECK(r.err == "csef bake: " + cfg +
                     ": assessor.shoulder_half_width = '1e308': must be in [0.05, 0.5] m, or -1 "
                     "(from the subject's height)\n");
  CHECK_FALSE(fs::exists(dir / "sw.h5"));
}

TEST_CASE("config values without an upper bound: a plan config with step = 1e308 is refused",
          "[config][ranges][hardening]") {
  const fs::path dir = config_copy();
  const std::string cfg = (dir / "step_1e308.ini").string();
  csef::test::write_text(cfg, with_value(read_text(dir / "table1_2dof.ini"), "csef.step", "1e308"));
  const std::string out = (dir / "step_plan").string();
  const csef::test::Run r = csef::test::csef_run({"plan", cfg, "--out", out, "--no-figure"});
  CHECK(r.code == 2);
  CHECK(r.err == "csef plan: " + cfg + ": csef.step = '1e308': must be in (0, 1] rad\n");
  CHECK_FALSE(fs::exists(out + ".csv"));
  CHECK_FALSE(fs::exists(out + ".h5"));
}

#if CSEF_HAVE_SIM
TEST_CASE("config values without an upper bound: simulate with hold_time = 1e6 is refused",
          "[config][ranges][hardening]") {
  const fs::path dir = config_copy();
  const std::string cfg = (dir / "hold_1e6.ini").string();
  csef::test::write_text(
      cfg, with_value(read_text(dir / "sim_guidance.ini"), "simulation.hold_time", "1e6"));
  const fs::path out = dir / "hold_out";
  const csef::test::Run r =
      csef::test::csef_run({"simulate", cfg, "--out", out.string(), "--no-figures"});
  CHECK(r.code == 2);
  CHECK(r.err ==
        "csef simulate: " + cfg + ": simulation.hold_time = '1e6': must be in [0, 60] s\n");
  CHECK_FALSE(fs::exists(out));
}
#endif

TEST_CASE("a number inside its range is read exactly", "[config][ranges]") {
  const csef::Result<csef::baker::BakeJob> job =
      csef::config::load_bake_config(csef::test::source_path("configs/s3_drilling.ini"));
  REQUIRE(job);
  CHECK(job->subject.upper_arm == 0.36);  // a real key held in an optional
  CHECK(job->subject.forearm == 0.37);
  CHECK(job->assessor->tau == 3.5);
  CHECK(job->assessor->rula.force_a == 1);
  CHECK(job->points == std::vector<int>{25, 25, 25, 25});
}
