#include "csef/cli/sim_config.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "csef/cli/parse.hpp"
#include "csef/config/text_file.hpp"
#include "csef/sim/sagittal_arm.hpp"
#include "sim_config_values.hpp"

namespace csef::cli {

namespace {

// The scenario's own keys (the shared ones: sim_config_values.hpp) and named sections.
const std::set<std::string> kSimulationKeys = {
    "simulation.seed", "simulation.methods",  "online.max_lead", "online.step",
    "online.tol",      "online.timeout",      "guidance.target", "drilling.point",
    "drilling.spread", "drilling.workpieces", "human.model",     "human.intent"};
const SectionKeys kSimSections = {{"subject",
                                   {{"field", "body_mass", "shoulder", "yaw", "height"},
                                    "a subject has field, body_mass, shoulder, yaw, height"}},
                                  {"start", {{"q"}, "a start has q"}}};

}  // namespace

Result<SimConfig> load_sim_config(const std::string& path) {
  // Regular files of bounded size only, as every config (csef/config/text_file.hpp).
  Result<SimConfigValues> read = SimConfigValues::read(path, kSimulationKeys, kSimSections);
  if (!read) return make_error(read.error());
  const SimConfigValues& v = read.value();
  SimConfig c;
  c.path = path;
  auto bad = [&](const std::string& key, const std::string& why) { return v.bad(key, why); };
  auto vec = [&](const std::string& key, auto& out) { return v.vec(key, out); };
  auto has = [&](const std::string& key) { return v.has(key); };
  auto text = [&](const std::string& key) { return std::string(trim(v.value(key))); };

  if (has("simulation.scenario")) {
    c.scenario = text("simulation.scenario");
    if (c.scenario != "guidance" && c.scenario != "drilling")
      return bad("simulation.scenario", "expected guidance, drilling or cocarrying");
  }
  if (has("human.model")) {
    const std::string model = text("human.model");
    if (model != "upper_limb4" && model != "planar2")
      return bad("human.model", "expected upper_limb4 or planar2");
    c.planar_human = model == "planar2";
  }
  if (has("human.intent")) {
    const std::string intent = text("human.intent");
    if (intent != "posture" && intent != "plan")
      return bad("human.intent", "expected posture or plan");
    c.base.plant.intent_follows_reference = intent == "plan";
  }
  if (c.planar_human && c.scenario != "guidance")
    return bad("human.model", "the 2-DoF human runs the guidance scenario only");
  // The 2-DoF human's postures are given as the planar arm's joints.
  auto posture = [&](const std::string& key, sim::Vector4& out) -> std::optional<Error> {
    if (!c.planar_human) return vec(key, out);
    if (!has(key)) return std::nullopt;
    Eigen::Vector2d p;
    if (auto e = vec(key, p)) return e;
    out = sim::limb_from_planar(p);
    return std::nullopt;
  };
  // The 2-DoF human's default target: the paper's planar q_opt = (pi/4, -pi/3) (section V-A).
  if (c.planar_human)
    c.target = sim::limb_from_planar(Eigen::Vector2d(0.7853981633974483, -1.0471975511965976));
  sim::TrialSpec& b = c.base;
  b.robot_seed << 0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966,
      0.7853981633974483;
  if (auto e = read_shared_sim_keys(
          v, {c.grid_points, b.start_delay, b.hold_time, b.human, b.plant, b.impedance,
              b.robot_seed, b.ptp, b.csef.potential.step, b.csef.timing.max_joint_speed}))
    return *e;
  for (auto e :
       {v.integer("simulation.seed", c.seed, 0, 1ll << 62), posture("guidance.target", c.target),
        vec("drilling.point", c.drill_point), v.real("drilling.spread", c.drill_spread, 0.0, false),
        v.integer("drilling.workpieces", c.workpieces, 1, 1000),
        v.real("online.max_lead", b.online_max_ahead, 0.0, false),
        v.real("online.step", b.online_step, 0.0, true),
        v.real("online.tol", b.online_tol, 0.0, true),
        v.real("online.timeout", b.online_timeout, 0.0, true)}) {
    if (e) return *e;
  }
  if (has("simulation.methods")) {
    c.methods.clear();
    std::stringstream list(v.value("simulation.methods"));
    for (std::string item; std::getline(list, item, ',');) {
      const std::string name(trim(item));
      const sim::Method m = name == "csef"     ? sim::Method::Csef
                            : name == "ptp"    ? sim::Method::Ptp
                            : name == "online" ? sim::Method::CsefOnline
                                               : static_cast<sim::Method>(-1);
      if (static_cast<int>(m) < 0) return bad("simulation.methods", "expected csef, ptp, online");
      if (std::find(c.methods.begin(), c.methods.end(), m) != c.methods.end())
        return bad("simulation.methods", "names '" + name + "' twice");
      c.methods.push_back(m);
    }
    if (c.methods.empty()) return bad("simulation.methods", "names no method");
  }
  if (c.planar_human &&
      std::find(c.methods.begin(), c.methods.end(), sim::Method::CsefOnline) != c.methods.end())
    return bad("simulation.methods", "online needs human.model = upper_limb4");

  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const std::vector<std::string> subjects = v.names("subject"), starts = v.names("start");
  if (subjects.empty()) return make_error(path + ": no [subject.<name>] section");
  for (const std::string& name : subjects) {
    SimSubject s;
    s.name = name;
    const std::string k = "subject." + name + ".";
    if (!has(k + "field"))
      return make_error(path + ": missing " + k + "field (the subject's CSEF bake config)");
    Result<BakeConfig> f = load_bake_config((dir / text(k + "field")).string());
    if (!f) return make_error(path + ": " + k + "field: " + f.error());
    const std::string model = c.planar_human ? "planar2" : "upper_limb4";
    if (f->kind != "csef" || f->model != model)
      return bad(k + "field", "needs a kind = csef, model = " + model + " bake config" +
                                  (c.planar_human ? " (human.model = planar2)" : ""));
    if (f->arms.size() != 1) return bad(k + "field", "needs a single arm (right or left)");
    s.field = std::move(f.value());
    if (has(k + "height") && !c.planar_human)
      return bad(k + "height", "only with human.model = planar2 (else the field sizes the arm)");
    for (auto e :
         {v.real(k + "body_mass", s.body_mass, 0.0, true), vec(k + "shoulder", s.shoulder),
          v.real(k + "yaw", s.yaw, -10.0, false), v.real(k + "height", s.height, 0.5, true)}) {
      if (e) return *e;
    }
    c.subjects.push_back(std::move(s));
  }
  if (starts.empty()) return make_error(path + ": no [start.<name>] section");
  for (const std::string& name : starts) {
    SimStart s;
    s.name = name;
    if (auto e = posture("start." + name + ".q", s.q)) return *e;
    c.starts.push_back(s);
  }
  return c;
}

}  // namespace csef::cli
