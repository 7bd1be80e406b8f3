#include "sim_config_values.hpp"

#include <algorithm>

#include "csef/config/text_file.hpp"

namespace csef::study {

const std::set<std::string>& shared_sim_keys() {
  static const std::set<std::string> keys = {"simulation.scenario",
                                             "simulation.grid_points",
                                             "simulation.start_delay",
                                             "simulation.hold_time",
                                             "human.stiffness",
                                             "human.damping",
                                             "human.intent_time_constant",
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
  return keys;
}

Result<SimConfigValues> SimConfigValues::read(const std::string& path,
                                              const std::set<std::string>& keys,
                                              const SectionKeys& sections) {
  Result<std::vector<std::pair<std::string, std::string>>> read = config::read_config_entries(path);
  if (!read) return make_error(read.error());
  SimConfigValues v;
  v.path_ = path;
  for (const auto& [key, value] : read.value()) {
    if (v.has(key)) return make_error(path + ": key '" + key + "' given more than once");
    const std::size_t dot1 = key.find('.'), dot = key.rfind('.');
    const std::string kind = key.substr(0, dot1);
    if (auto s = sections.find(kind); s != sections.end()) {
      const std::string name = dot > dot1 ? key.substr(dot1 + 1, dot - dot1 - 1) : "";
      if (name.empty() || !s->second.first.count(key.substr(dot + 1)))
        return make_error(path + ": unknown key '" + key + "' (" + s->second.second + ")");
      if (std::find(v.named_.begin(), v.named_.end(), std::pair(kind, name)) == v.named_.end())
        v.named_.emplace_back(kind, name);
    } else if (!keys.count(key) && !shared_sim_keys().count(key)) {
      return make_error(path + ": unknown key '" + key + "'");
    }
    v.values_[key] = value;
  }
  return v;
}

std::vector<std::string> SimConfigValues::names(const std::string& kind) const {
  std::vector<std::string> out;
  for (const auto& [k, name] : named_)
    if (k == kind) out.push_back(name);
  return out;
}

Error SimConfigValues::bad(const std::string& key, const std::string& why) const {
  return make_error(path_ + ": " + key + " = '" + std::string(config::trim(value(key))) + "': " + why);
}

std::optional<Error> SimConfigValues::real(const std::string& key, double& out, double lo,
                                           bool open, double hi) const {
  if (!has(key)) return std::nullopt;
  Result<double> v = config::parse_real(value(key));
  if (!v) return bad(key, v.error());
  if (open ? !(*v > lo) : !(*v >= lo))
    return bad(key, std::string("must be ") + (open ? "> " : ">= ") + std::to_string(lo));
  if (*v > hi) return bad(key, "must be <= " + std::to_string(hi));
  out = *v;
  return std::nullopt;
}

std::optional<Error> SimConfigValues::boolean(const std::string& key, bool& out) const {
  if (!has(key)) return std::nullopt;
  Result<bool> v = config::parse_bool(value(key));
  if (!v) return bad(key, v.error());
  out = *v;
  return std::nullopt;
}

std::optional<Error> read_shared_sim_keys(const SimConfigValues& v, const SharedSimOptions& to) {
  for (auto e :
       {v.integer("simulation.grid_points", to.grid_points, 5, 61),
        v.real("simulation.start_delay", to.start_delay, 0.0, false),
        v.real("simulation.hold_time", to.hold_time, 0.0, false),
        v.real("human.stiffness", to.human.stiffness, 0.0, false),
        v.real("human.damping", to.human.damping, 0.0, false),
        v.real("human.intent_time_constant", to.plant.intent_time_constant, 0.0, false),
        v.real("grasp.stiffness", to.plant.grasp.stiffness, 0.0, false),
        v.real("grasp.damping", to.plant.grasp.damping, 0.0, false),
        v.real("robot.translational_stiffness", to.impedance.translational_stiffness, 0.0, true),
        v.real("robot.rotational_stiffness", to.impedance.rotational_stiffness, 0.0, true),
        v.real("robot.filter", to.impedance.filter, 0.0, true), v.vec("robot.seed", to.robot_seed),
        v.integer("plant.substeps", to.plant.substeps, 1, 100),
        v.boolean("plant.friction", to.plant.friction),
        v.real("ptp.max_hand_speed", to.ptp.max_hand_speed, 0.0, true),
        v.real("csef.step", to.csef_step, 0.0, true),
        v.real("csef.max_joint_speed", to.csef_max_joint_speed, 0.0, true)}) {
    if (e) return e;
  }
  // The filter is a blend per tick: 1 follows the target at once, more would overshoot it.
  if (to.impedance.filter > 1.0) return v.bad("robot.filter", "must be in (0, 1]");
  return std::nullopt;
}

}  // namespace csef::study
