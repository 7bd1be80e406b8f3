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

namespace csef::cli {

namespace {

const std::set<std::string> kSimulationKeys = {"simulation.scenario",
                                               "simulation.seed",
                                               "simulation.grid_points",
                                               "simulation.start_delay",
                                               "simulation.hold_time",
                                               "simulation.methods",
                                               "online.max_lead",
                                               "online.step",
                                               "online.tol",
                                               "online.timeout",
                                               "guidance.target",
                                               "drilling.point",
                                               "drilling.spread",
                                               "drilling.workpieces",
                                               "human.stiffness",
                                               "human.damping",
                                               "human.intent_time_constant",
                                               "human.model",
                                               "human.intent",
                                               "grasp.stiffness",
                                               "grasp.damping",
                                               "robot.translational_stiffness",
                                               "robot.rotational_stiffness",
                                               "robot.filter",
                                               "robot.seed",
                                               "plant.substeps",
                                               "plant.friction",
                                               "ptp.max_hand_speed",
                                               "csef.step",
                                               "csef.max_joint_speed"};
const std::set<std::string> kSubjectKeys = {"field", "body_mass", "shoulder", "yaw", "height"};

}  // namespace

Result<SimConfig> load_sim_config(const std::string& path) {
  // Regular files of bounded size only, as every config (csef/config/text_file.hpp).
  Result<std::vector<std::pair<std::string, std::string>>> read = config::read_config_entries(path);
  if (!read) return make_error(read.error());
  const std::vector<std::pair<std::string, std::string>>& entries = read.value();
  SimConfig c;
  c.path = path;
  std::map<std::string, std::string> values;
  std::vector<std::string> subjects, starts;
  auto remember = [](std::vector<std::string>& order, const std::string& name) {
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
  };
  for (const auto& [key, value] : entries) {
    if (values.count(key)) return make_error(path + ": key '" + key + "' given more than once");
    const std::size_t dot = key.rfind('.');
    if (key.rfind("subject.", 0) == 0) {
      const std::string name = key.substr(8, dot > 8 ? dot - 8 : 0), field = key.substr(dot + 1);
      if (dot <= 8 || name.empty() || !kSubjectKeys.count(field))
        return make_error(path + ": unknown key '" + key +
                          "' (a subject has field, body_mass, shoulder, yaw, height)");
      remember(subjects, name);
    } else if (key.rfind("start.", 0) == 0) {
      const std::string name = key.substr(6, dot > 6 ? dot - 6 : 0), field = key.substr(dot + 1);
      if (dot <= 6 || name.empty() || field != "q")
        return make_error(path + ": unknown key '" + key + "' (a start has q)");
      remember(starts, name);
    } else if (!kSimulationKeys.count(key)) {
      return make_error(path + ": unknown key '" + key + "'");
    }
    values[key] = value;
  }
  auto bad = [&](const std::string& key, const std::string& why) {
    return make_error(path + ": " + key + " = '" + std::string(trim(values.at(key))) + "': " + why);
  };
  auto real = [&](const std::string& key, double& out, double lo,
                  bool open) -> std::optional<Error> {
    if (!values.count(key)) return std::nullopt;
    Result<double> v = parse_real(values.at(key));
    if (!v) return bad(key, v.error());
    if (open ? !(*v > lo) : !(*v >= lo))
      return bad(key, std::string("must be ") + (open ? "> " : ">= ") + std::to_string(lo));
    out = *v;
    return std::nullopt;
  };
  auto vec = [&](const std::string& key, auto& out) -> std::optional<Error> {
    if (!values.count(key)) return std::nullopt;
    Result<std::vector<double>> v = parse_real_list(values.at(key));
    if (!v) return bad(key, v.error());
    if (static_cast<long>(v->size()) != out.size())
      return bad(key, "needs " + std::to_string(out.size()) + " comma-separated numbers");
    for (long i = 0; i < out.size(); ++i) out(i) = (*v)[static_cast<std::size_t>(i)];
    return std::nullopt;
  };
  auto integer = [&](const std::string& key, auto& out, long long lo,
                     long long hi) -> std::optional<Error> {
    if (!values.count(key)) return std::nullopt;
    Result<long long> v = parse_integer(values.at(key), lo, hi);
    if (!v) return bad(key, v.error());
    out = static_cast<std::remove_reference_t<decltype(out)>>(*v);
    return std::nullopt;
  };

  if (values.count("simulation.scenario")) {
    c.scenario = std::string(trim(values.at("simulation.scenario")));
    if (c.scenario != "guidance" && c.scenario != "drilling")
      return bad("simulation.scenario", "expected guidance, drilling or cocarrying");
  }
  if (values.count("human.model")) {
    const std::string model(trim(values.at("human.model")));
    if (model != "upper_limb4" && model != "planar2")
      return bad("human.model", "expected upper_limb4 or planar2");
    c.planar_human = model == "planar2";
  }
  if (values.count("human.intent")) {
    const std::string intent(trim(values.at("human.intent")));
    if (intent != "posture" && intent != "plan")
      return bad("human.intent", "expected posture or plan");
    c.base.plant.intent_follows_reference = intent == "plan";
  }
  if (c.planar_human && c.scenario != "guidance")
    return bad("human.model", "the 2-DoF human runs the guidance scenario only");
  // The 2-DoF human's postures are given as the planar arm's joints.
  auto posture = [&](const std::string& key, sim::Vector4& out) -> std::optional<Error> {
    if (!c.planar_human) return vec(key, out);
    if (!values.count(key)) return std::nullopt;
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
  bool friction = b.plant.friction;
  for (auto e :
       {integer("simulation.seed", c.seed, 0, 1ll << 62),
        integer("simulation.grid_points", c.grid_points, 5, 61),
        real("simulation.start_delay", b.start_delay, 0.0, false),
        real("simulation.hold_time", b.hold_time, 0.0, false),
        posture("guidance.target", c.target),
        vec("drilling.point", c.drill_point),
        real("drilling.spread", c.drill_spread, 0.0, false),
        integer("drilling.workpieces", c.workpieces, 1, 1000),
        real("human.stiffness", b.human.stiffness, 0.0, false),
        real("human.damping", b.human.damping, 0.0, false),
        real("human.intent_time_constant", b.plant.intent_time_constant, 0.0, false),
        real("grasp.stiffness", b.plant.grasp.stiffness, 0.0, false),
        real("grasp.damping", b.plant.grasp.damping, 0.0, false),
        real("robot.translational_stiffness", b.impedance.translational_stiffness, 0.0, true),
        real("robot.rotational_stiffness", b.impedance.rotational_stiffness, 0.0, true),
        real("robot.filter", b.impedance.filter, 0.0, true),
        vec("robot.seed", b.robot_seed),
        integer("plant.substeps", b.plant.substeps, 1, 100),
        real("ptp.max_hand_speed", b.ptp.max_hand_speed, 0.0, true),
        real("csef.step", b.csef.potential.step, 0.0, true),
        real("csef.max_joint_speed", b.csef.timing.max_joint_speed, 0.0, true),
        real("online.max_lead", b.online_max_ahead, 0.0, false),
        real("online.step", b.online_step, 0.0, true),
        real("online.tol", b.online_tol, 0.0, true),
        real("online.timeout", b.online_timeout, 0.0, true)}) {
    if (e) return *e;
  }
  if (b.impedance.filter > 1.0) return bad("robot.filter", "must be in (0, 1]");
  if (values.count("simulation.methods")) {
    c.methods.clear();
    std::stringstream list(values.at("simulation.methods"));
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
  if (values.count("plant.friction")) {
    Result<bool> f = parse_bool(values.at("plant.friction"));
    if (!f) return bad("plant.friction", f.error());
    friction = *f;
  }
  b.plant.friction = friction;

  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (subjects.empty()) return make_error(path + ": no [subject.<name>] section");
  for (const std::string& name : subjects) {
    SimSubject s;
    s.name = name;
    const std::string k = "subject." + name + ".";
    if (!values.count(k + "field"))
      return make_error(path + ": missing " + k + "field (the subject's CSEF bake config)");
    Result<BakeConfig> f =
        load_bake_config((dir / std::string(trim(values.at(k + "field")))).string());
    if (!f) return make_error(path + ": " + k + "field: " + f.error());
    const std::string model = c.planar_human ? "planar2" : "upper_limb4";
    if (f->kind != "csef" || f->model != model)
      return bad(k + "field", "needs a kind = csef, model = " + model + " bake config" +
                                  (c.planar_human ? " (human.model = planar2)" : ""));
    if (f->arms.size() != 1) return bad(k + "field", "needs a single arm (right or left)");
    s.field = std::move(f.value());
    if (values.count(k + "height") && !c.planar_human)
      return bad(k + "height", "only with human.model = planar2 (else the field sizes the arm)");
    for (auto e : {real(k + "body_mass", s.body_mass, 0.0, true), vec(k + "shoulder", s.shoulder),
                   real(k + "yaw", s.yaw, -10.0, false), real(k + "height", s.height, 0.5, true)}) {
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
