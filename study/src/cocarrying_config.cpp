#include "csef/study/cocarrying_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "csef/config/parse.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/config/text_file.hpp"
#include "sim_config_values.hpp"

namespace csef::study {

namespace {

// The scenario's own keys (the shared ones: sim_config_values.hpp) and named sections.
const std::set<std::string> kCocarryingKeys = {"cocarrying.target",   "object_link.stiffness",
                                               "object_link.damping", "robot.base_left",
                                               "robot.base_right",    "csef.eps"};
const SectionKeys kCocarryingSections = {
    {"subject",
     {{"field", "body_mass", "torso", "yaw"}, "a subject has field, body_mass, torso, yaw"}},
    {"object",
     {{"width", "depth", "mass", "human_share"}, "an object has width, depth, mass, human_share"}},
    {"start", {{"center", "tilt", "turn", "q"}, "a start has center, tilt, turn, q"}}};

}  // namespace

namespace cocarrying_keys {

// docs/configs.md, "Co-carrying configs": the shared keys, then the scenario's own.
std::vector<config::KeySpec> make_table() {
  using config::closed, config::open_lo;
  using enum config::KeyType;
  std::vector<config::KeySpec> t = shared_sim_key_specs();
  t.insert(t.end(), {
      closed("cocarrying.target", RealList, -2.0, 2.0, "m"),
      closed("object_link.stiffness", Real, 0.0, 1e6, "N/m"),
      closed("object_link.damping", Real, 0.0, 1e4, "N s/m"),
      closed("robot.base_left", RealList, -10.0, 10.0, "m"),
      closed("robot.base_right", RealList, -10.0, 10.0, "m"),
      open_lo(closed("csef.eps", Real, 0.0, 1.0, "m")),
      closed("subject.*.body_mass", Real, 20.0, 300.0, "kg"),
      closed("subject.*.torso", RealList, -10.0, 10.0, "m"),
      closed("subject.*.yaw", Real, -10.0, 10.0, "rad"),
      closed("object.*.width", Real, 0.05, 1.5, "m"),
      closed("object.*.depth", Real, 0.05, 1.5, "m"),
      closed("object.*.mass", Real, 0.0, 30.0, "kg"),
      closed("object.*.human_share", Real, 0.0, 1.0, ""),
      closed("start.*.center", RealList, -2.0, 2.0, "m"),
      closed("start.*.tilt", Real, -1.5, 1.5, "rad"),
      closed("start.*.turn", Real, -1.5, 1.5, "rad"),
      closed("start.*.q", RealList, -10.0, 10.0, "rad"),
  });
  return t;
}

}  // namespace cocarrying_keys

std::span<const config::KeySpec> cocarrying_config_key_specs() {
  static const std::vector<config::KeySpec> table = cocarrying_keys::make_table();
  return table;
}

bool is_cocarrying_config(const std::string& path) {
  auto read = config::read_config_entries(path);
  if (!read) return false;
  for (const auto& [key, value] : read.value())
    if (key == "simulation.scenario") return config::trim(value) == "cocarrying";
  return false;
}

namespace {

// The model options every trial shares: robots, object link, planner.
std::optional<Error> read_cocarrying_options(const SimConfigValues& v, CocarryingConfig& c) {
  sim::CocarryingSpec& b = c.base;
  b.robot_seed << 0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966,
      0.7853981633974483;
  b.base_left.translation() = Eigen::Vector3d(0.0, -0.3, 0.0);
  b.base_right.translation() = Eigen::Vector3d(0.0, 0.3, 0.0);
  // Carrying holds the object's attitude: stiffer in rotation than Franka's 10 Nm/rad.
  b.impedance.rotational_stiffness = 30.0;
  b.impedance.filter = 0.02;
  Eigen::Vector3d base_l = b.base_left.translation(), base_r = b.base_right.translation();
  if (auto e = read_shared_sim_keys(
          v, {c.grid_points, b.start_delay, b.hold_time, b.human, c.population, b.plant.plant, b.impedance,
              b.robot_seed, b.ptp, b.bimanual.potential.step, b.bimanual.timing.max_joint_speed, b.design}))
    return e;
  for (auto e : {v.vec("cocarrying.target", c.target),
                 v.real("object_link.stiffness", b.plant.object_stiffness),
                 v.real("object_link.damping", b.plant.object_damping),
                 v.vec("robot.base_left", base_l), v.vec("robot.base_right", base_r),
                 v.real("csef.eps", b.bimanual.eps)}) {
    if (e) return e;
  }
  b.base_left.translation() = base_l;
  b.base_right.translation() = base_r;
  if (auto e = read_robot_keys(v, b.robot_model, b.impedance)) return e;
  if ((base_l - base_r).norm() < 0.2)
    return v.bad("robot.base_right", "the two Panda bases must be at least 0.2 m apart");
  return std::nullopt;
}

// [subject.NAME]: each subject's arm = both CSEF bake config and body.
std::optional<Error> read_cocarrying_subjects(const SimConfigValues& v, CocarryingConfig& c) {
  const std::string& path = v.path();
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const std::vector<std::string> subjects = v.names("subject");
  if (subjects.empty()) return make_error(path + ": no [subject.<name>] section");
  for (const std::string& name : subjects) {
    CocarryingSubject s;
    s.name = name;
    const std::string k = "subject." + name + ".";
    if (!v.has(k + "field"))
      return make_error(path + ": missing " + k +
                        "field (the subject's arm = both CSEF bake config)");
    Result<baker::BakeJob> f =
        config::load_bake_config((dir / std::string(config::trim(v.value(k + "field")))).string());
    if (!f) return make_error(path + ": " + k + "field: " + f.error());
    if (f->kind != "csef" || !fields::is_model<fields::UpperLimb4>(f->model))
      return v.bad(k + "field", "needs a kind = csef, model = upper_limb4 bake config");
    if (f->arms.size() != 2)
      return v.bad(k + "field", "co-carrying needs arm = both (one field per arm)");
    s.field = std::move(f.value());
    for (auto e : {v.real(k + "body_mass", s.body_mass), v.vec(k + "torso", s.torso),
                   v.real(k + "yaw", s.yaw)}) {
      if (e) return e;
    }
    c.subjects.push_back(std::move(s));
  }
  return std::nullopt;
}

// [object.NAME] and [start.NAME].
std::optional<Error> read_objects_and_starts(const SimConfigValues& v, CocarryingConfig& c) {
  const std::vector<std::string> objects = v.names("object"), starts = v.names("start");
  if (objects.empty()) return make_error(v.path() + ": no [object.<name>] section");
  for (const std::string& name : objects) {
    CocarryingObject o;
    o.name = name;
    const std::string k = "object." + name + ".";
    for (auto e : {v.real(k + "width", o.width), v.real(k + "depth", o.depth),
                   v.real(k + "mass", o.mass), v.real(k + "human_share", o.human_share)}) {
      if (e) return e;
    }
    c.objects.push_back(o);
  }
  if (starts.empty()) return make_error(v.path() + ": no [start.<name>] section");
  for (const std::string& name : starts) {
    CocarryingStart s;
    s.name = name;
    const std::string k = "start." + name + ".";
    for (auto e : {v.vec(k + "center", s.center), v.real(k + "tilt", s.tilt),
                   v.real(k + "turn", s.turn), v.vec(k + "q", s.q)}) {
      if (e) return e;
    }
    c.starts.push_back(s);
  }
  return std::nullopt;
}

}  // namespace

Result<CocarryingConfig> load_cocarrying_config(const std::string& path) {
  Result<SimConfigValues> read = SimConfigValues::read(path, kCocarryingKeys, kCocarryingSections,
                                                         cocarrying_config_key_specs());
  if (!read) return make_error(read.error());
  const SimConfigValues& v = read.value();
  CocarryingConfig c;
  c.path = path;
  if (!v.has("simulation.scenario") || config::trim(v.value("simulation.scenario")) != "cocarrying")
    return make_error(path + ": simulation.scenario must be cocarrying");
  for (auto step : {read_cocarrying_options, read_cocarrying_subjects, read_objects_and_starts})
    if (std::optional<Error> e = step(v, c)) return *e;
  return c;
}

}  // namespace csef::study
