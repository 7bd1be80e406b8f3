#include "sim_config_values.hpp"

#include <algorithm>
#include <filesystem>

#include "csef/config/text_file.hpp"
#include "csef/sim/panda_model.hpp"

namespace csef::study {

const std::set<std::string>& shared_sim_keys() {
  static const std::set<std::string> keys = {"simulation.scenario",
                                             "simulation.grid_points",
                                             "simulation.start_delay",
                                             "simulation.hold_time",
                                             "simulation.timing",
                                             "simulation.motion_time",
                                             "simulation.peak_hand_speed",
                                             "human.stiffness",
                                             "human.damping",
                                             "human.stiffness_spread",
                                             "human.adaptation_time",
                                             "human.adaptation_spread",
                                             "human.reaction_delay",
                                             "human.reaction_delay_sd",
                                             "human.swivel",
                                             "human.swivel_offset_sd",
                                             "human.seed",
                                             "grasp.stiffness",
                                             "grasp.damping",
                                             "robot.translational_stiffness",
                                             "robot.rotational_stiffness",
                                             "robot.urdf",
                                             "robot.urdf_base_link",
                                             "robot.urdf_tip_link",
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
                                              const SectionKeys& sections,
                                              std::span<const config::KeySpec> specs) {
  Result<std::vector<std::pair<std::string, std::string>>> read = config::read_config_entries(path);
  if (!read) return make_error(read.error());
  SimConfigValues v;
  v.path_ = path;
  v.specs_ = specs;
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
      if (key == "human.intent" || key == "human.intent_time_constant")
        return make_error(path + ": key '" + key +
                          "' was replaced by human.swivel and human.adaptation_time "
                          "(docs/simulation.md, \"The human model\")");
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
  return config::key_error(path_, key, value(key), why);
}

const config::KeySpec& SimConfigValues::spec(const std::string& key) const {
  return config::key_spec_or_refusal(specs_, key);
}

std::optional<Error> SimConfigValues::real(const std::string& key, double& out) const {
  if (!has(key)) return std::nullopt;
  Result<double> v = config::check_real(spec(key), value(key));
  if (!v) return bad(key, v.error());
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

std::vector<config::KeySpec> shared_sim_key_specs() {
  using config::closed, config::open_lo;
  using enum config::KeyType;
  // Times bound the trial: at most 10 s + 60 s around the motion (docs/configs.md gives the
  // log size this allows).
  return {
      closed("simulation.grid_points", Integer, 5, 61, ""),
      closed("simulation.start_delay", Real, 0.0, 10.0, "s"),
      closed("simulation.hold_time", Real, 0.0, 60.0, "s"),
      open_lo(closed("simulation.motion_time", Real, 0.0, 30.0, "s")),
      closed("simulation.peak_hand_speed", Real, 0.01, 2.0, "m/s"),
      closed("human.stiffness", Real, 0.0, 1000.0, "Nm/rad"),
      closed("human.stiffness_spread", Real, 1.0, 10.0, ""),
      closed("human.damping", Real, 0.0, 100.0, "Nm s/rad"),
      closed("human.adaptation_time", Real, 0.0, 60.0, "s"),
      closed("human.adaptation_spread", Real, 1.0, 10.0, ""),
      closed("human.reaction_delay", Real, 0.0, 2.0, "s"),
      closed("human.reaction_delay_sd", Real, 0.0, 1.0, "s"),
      closed("human.swivel_offset_sd", Real, 0.0, 1.0, "rad"),
      closed("human.seed", Integer, 0, 1ll << 62, ""),
      closed("grasp.stiffness", Real, 0.0, 100000.0, "N/m"),
      closed("grasp.damping", Real, 0.0, 1000.0, "N s/m"),
      open_lo(closed("robot.translational_stiffness", Real, 0.0, 5000.0, "N/m")),
      open_lo(closed("robot.rotational_stiffness", Real, 0.0, 500.0, "Nm/rad")),
      open_lo(closed("robot.filter", Real, 0.0, 1.0, "")),
      closed("robot.seed", RealList, -10.0, 10.0, "rad"),
      closed("plant.substeps", Integer, 1, 100, ""),
      closed("ptp.max_hand_speed", Real, 0.05, 5.0, "m/s"),
      open_lo(closed("csef.step", Real, 0.0, 0.1, "rad")),
      closed("csef.max_joint_speed", Real, 0.1, 10.0, "rad/s"),
  };
}

std::optional<Error> read_robot_keys(const SimConfigValues& v, sim::RobotDescription& robot,
                                     robot::ImpedanceOptions& impedance) {
  if (!v.has("robot.urdf")) {
    for (const char* key : {"robot.urdf_base_link", "robot.urdf_tip_link"})
      if (v.has(key)) return v.bad(key, "only with robot.urdf");
    return std::nullopt;
  }
  sim::UrdfOptions options;
  if (v.has("robot.urdf_base_link"))
    options.base_link = std::string(config::trim(v.value("robot.urdf_base_link")));
  if (v.has("robot.urdf_tip_link"))
    options.tip_link = std::string(config::trim(v.value("robot.urdf_tip_link")));
  const std::filesystem::path file =
      std::filesystem::path(v.path()).parent_path() / std::string(config::trim(v.value("robot.urdf")));
  Result<sim::RobotDescription> d = sim::load_robot_description(file.string(), options);
  if (!d) return v.bad("robot.urdf", d.error());
  Result<sim::PandaModel> m = sim::make_robot_model(*d);
  if (!m) return v.bad("robot.urdf", m.error());
  impedance.max_torque = m->limits().effort;
  robot = std::move(*d);
  return std::nullopt;
}

std::optional<Error> read_shared_sim_keys(const SimConfigValues& v, const SharedSimOptions& to) {
  for (auto e :
       {v.integer("simulation.grid_points", to.grid_points),
        v.real("simulation.start_delay", to.start_delay),
        v.real("simulation.hold_time", to.hold_time),
        v.real("human.stiffness", to.population.stiffness),
        v.real("human.stiffness_spread", to.population.stiffness_spread),
        v.real("human.damping", to.human.damping),
        v.real("human.adaptation_time", to.population.adaptation_time),
        v.real("human.adaptation_spread", to.population.adaptation_spread),
        v.real("human.reaction_delay", to.population.reaction_delay),
        v.real("human.reaction_delay_sd", to.population.reaction_delay_sd),
        v.real("human.swivel_offset_sd", to.population.swivel_offset_sd),
        v.integer("human.seed", to.population.seed),
        v.real("grasp.stiffness", to.plant.grasp.stiffness),
        v.real("grasp.damping", to.plant.grasp.damping),
        v.real("robot.translational_stiffness", to.impedance.translational_stiffness),
        v.real("robot.rotational_stiffness", to.impedance.rotational_stiffness),
        v.real("robot.filter", to.impedance.filter), v.vec("robot.seed", to.robot_seed),
        v.integer("plant.substeps", to.plant.substeps),
        v.boolean("plant.friction", to.plant.friction),
        v.real("ptp.max_hand_speed", to.ptp.max_hand_speed),
        v.real("csef.step", to.csef_step),
        v.real("csef.max_joint_speed", to.csef_max_joint_speed),
        v.real("simulation.motion_time", to.design.motion_time),
        v.real("simulation.peak_hand_speed", to.design.peak_hand_speed)}) {
    if (e) return e;
  }
  if (v.has("human.swivel")) {
    Result<sim::SwivelCriterion> c = sim::swivel_criterion_from_string(v.value("human.swivel"));
    if (!c) return v.bad("human.swivel", "expected hang, effort, head, plan or passive");
    to.plant.intent.swivel = *c;
  }
  if (v.has("simulation.timing")) {
    const std::optional<sim::Timing> t = sim::timing_from_string(v.value("simulation.timing"));
    if (!t) return v.bad("simulation.timing", "expected duration, hand_speed or planner");
    to.design.timing = *t;
  }
  return std::nullopt;
}

}  // namespace csef::study
