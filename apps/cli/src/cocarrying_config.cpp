#include "csef/cli/cocarrying_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "csef/cli/parse.hpp"
#include "csef/config/text_file.hpp"

namespace csef::cli {

namespace {

const std::set<std::string> kKeys = {"simulation.scenario",
                                     "simulation.grid_points",
                                     "simulation.start_delay",
                                     "simulation.hold_time",
                                     "cocarrying.target",
                                     "human.stiffness",
                                     "human.damping",
                                     "human.intent_time_constant",
                                     "grasp.stiffness",
                                     "grasp.damping",
                                     "object_link.stiffness",
                                     "object_link.damping",
                                     "robot.base_left",
                                     "robot.base_right",
                                     "robot.seed",
                                     "robot.translational_stiffness",
                                     "robot.rotational_stiffness",
                                     "robot.filter",
                                     "plant.substeps",
                                     "plant.friction",
                                     "ptp.max_hand_speed",
                                     "csef.step",
                                     "csef.max_joint_speed",
                                     "csef.eps"};
// Per named section: its keys, and the message listing them.
const std::map<std::string, std::pair<std::set<std::string>, std::string>> kSections = {
    {"subject",
     {{"field", "body_mass", "torso", "yaw"}, "a subject has field, body_mass, torso, yaw"}},
    {"object",
     {{"width", "depth", "mass", "human_share"}, "an object has width, depth, mass, human_share"}},
    {"start", {{"center", "tilt", "turn", "q"}, "a start has center, tilt, turn, q"}}};

}  // namespace

bool is_cocarrying_config(const std::string& path) {
  auto read = config::read_config_entries(path);
  if (!read) return false;
  for (const auto& [key, value] : read.value())
    if (key == "simulation.scenario") return trim(value) == "cocarrying";
  return false;
}

Result<CocarryingConfig> load_cocarrying_config(const std::string& path) {
  auto read = config::read_config_entries(path);
  if (!read) return make_error(read.error());
  CocarryingConfig c;
  c.path = path;
  std::map<std::string, std::string> values;
  std::map<std::string, std::vector<std::string>> named;  // section -> names in order
  for (const auto& [key, value] : read.value()) {
    if (values.count(key)) return make_error(path + ": key '" + key + "' given more than once");
    const std::size_t dot1 = key.find('.'), dot = key.rfind('.');
    const std::string section = key.substr(0, dot1);
    if (auto s = kSections.find(section); s != kSections.end()) {
      const std::string name = dot > dot1 ? key.substr(dot1 + 1, dot - dot1 - 1) : "";
      if (name.empty() || !s->second.first.count(key.substr(dot + 1)))
        return make_error(path + ": unknown key '" + key + "' (" + s->second.second + ")");
      auto& order = named[section];
      if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    } else if (!kKeys.count(key)) {
      return make_error(path + ": unknown key '" + key + "'");
    }
    values[key] = value;
  }
  auto bad = [&](const std::string& key, const std::string& why) {
    return make_error(path + ": " + key + " = '" + std::string(trim(values.at(key))) + "': " + why);
  };
  auto real = [&](const std::string& key, double& out, double lo, bool open,
                  double hi = INFINITY) -> std::optional<Error> {
    if (!values.count(key)) return std::nullopt;
    Result<double> v = parse_real(values.at(key));
    if (!v) return bad(key, v.error());
    if (open ? !(*v > lo) : !(*v >= lo))
      return bad(key, std::string("must be ") + (open ? "> " : ">= ") + std::to_string(lo));
    if (*v > hi) return bad(key, "must be <= " + std::to_string(hi));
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

  if (!values.count("simulation.scenario") ||
      trim(values.at("simulation.scenario")) != "cocarrying")
    return make_error(path + ": simulation.scenario must be cocarrying");
  sim::CocarryingSpec& b = c.base;
  b.robot_seed << 0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966,
      0.7853981633974483;
  b.base_left.translation() = Eigen::Vector3d(0.0, -0.3, 0.0);
  b.base_right.translation() = Eigen::Vector3d(0.0, 0.3, 0.0);
  // Carrying holds the object's attitude: stiffer in rotation than Franka's 10 Nm/rad.
  b.impedance.rotational_stiffness = 30.0;
  b.impedance.filter = 0.02;
  Eigen::Vector3d base_l = b.base_left.translation(), base_r = b.base_right.translation();
  double grid_points = 0.0, substeps = 1.0;
  for (auto e :
       {real("simulation.grid_points", grid_points, 5.0, false, 61.0),
        real("simulation.start_delay", b.start_delay, 0.0, false),
        real("simulation.hold_time", b.hold_time, 0.0, false),
        vec("cocarrying.target", c.target),
        real("human.stiffness", b.human.stiffness, 0.0, true),
        real("human.damping", b.human.damping, 0.0, true),
        real("human.intent_time_constant", b.plant.plant.intent_time_constant, 0.0, false),
        real("grasp.stiffness", b.plant.plant.grasp.stiffness, 0.0, false),
        real("grasp.damping", b.plant.plant.grasp.damping, 0.0, false),
        real("object_link.stiffness", b.plant.object_stiffness, 0.0, false),
        real("object_link.damping", b.plant.object_damping, 0.0, false),
        vec("robot.base_left", base_l),
        vec("robot.base_right", base_r),
        vec("robot.seed", b.robot_seed),
        real("robot.translational_stiffness", b.impedance.translational_stiffness, 0.0, true),
        real("robot.rotational_stiffness", b.impedance.rotational_stiffness, 0.0, true),
        real("robot.filter", b.impedance.filter, 0.0, true, 1.0),
        real("plant.substeps", substeps, 1.0, false, 100.0),
        real("ptp.max_hand_speed", b.ptp.max_hand_speed, 0.0, true),
        real("csef.step", b.bimanual.potential.step, 0.0, true),
        real("csef.max_joint_speed", b.bimanual.timing.max_joint_speed, 0.0, true),
        real("csef.eps", b.bimanual.eps, 0.0, true)}) {
    if (e) return *e;
  }
  if (grid_points != std::floor(grid_points))
    return bad("simulation.grid_points", "must be an integer");
  if (substeps != std::floor(substeps)) return bad("plant.substeps", "must be an integer");
  c.grid_points = static_cast<int>(grid_points);
  b.plant.plant.substeps = static_cast<int>(substeps);
  b.base_left.translation() = base_l;
  b.base_right.translation() = base_r;
  if ((base_l - base_r).norm() < 0.2)
    return bad("robot.base_right", "the two Panda bases must be at least 0.2 m apart");
  if (values.count("plant.friction")) {
    Result<bool> f = parse_bool(values.at("plant.friction"));
    if (!f) return bad("plant.friction", f.error());
    b.plant.plant.friction = *f;
  }

  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (named["subject"].empty()) return make_error(path + ": no [subject.<name>] section");
  for (const std::string& name : named["subject"]) {
    CocarryingSubject s;
    s.name = name;
    const std::string k = "subject." + name + ".";
    if (!values.count(k + "field"))
      return make_error(path + ": missing " + k +
                        "field (the subject's arm = both CSEF bake config)");
    Result<BakeConfig> f =
        load_bake_config((dir / std::string(trim(values.at(k + "field")))).string());
    if (!f) return make_error(path + ": " + k + "field: " + f.error());
    if (f->kind != "csef" || f->model != "upper_limb4")
      return bad(k + "field", "needs a kind = csef, model = upper_limb4 bake config");
    if (f->arms.size() != 2)
      return bad(k + "field", "co-carrying needs arm = both (one field per arm)");
    s.field = std::move(f.value());
    for (auto e : {real(k + "body_mass", s.body_mass, 0.0, true), vec(k + "torso", s.torso),
                   real(k + "yaw", s.yaw, -10.0, false, 10.0)}) {
      if (e) return *e;
    }
    c.subjects.push_back(std::move(s));
  }
  if (named["object"].empty()) return make_error(path + ": no [object.<name>] section");
  for (const std::string& name : named["object"]) {
    CocarryingObject o;
    o.name = name;
    const std::string k = "object." + name + ".";
    for (auto e :
         {real(k + "width", o.width, 0.05, false, 1.5),
          real(k + "depth", o.depth, 0.05, false, 1.5), real(k + "mass", o.mass, 0.0, false, 30.0),
          real(k + "human_share", o.human_share, 0.0, false, 1.0)}) {
      if (e) return *e;
    }
    c.objects.push_back(o);
  }
  if (named["start"].empty()) return make_error(path + ": no [start.<name>] section");
  for (const std::string& name : named["start"]) {
    CocarryingStart s;
    s.name = name;
    const std::string k = "start." + name + ".";
    for (auto e : {vec(k + "center", s.center), real(k + "tilt", s.tilt, -1.5, false, 1.5),
                   real(k + "turn", s.turn, -1.5, false, 1.5), vec(k + "q", s.q)}) {
      if (e) return *e;
    }
    c.starts.push_back(s);
  }
  return c;
}

}  // namespace csef::cli
