#include "csef/study/sim_config.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "csef/config/parse.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/config/text_file.hpp"
#include "csef/sim/sagittal_arm.hpp"
#include "sim_config_values.hpp"

namespace csef::study {

namespace {

// The scenario's own keys (the shared ones: sim_config_values.hpp) and named sections.
const std::set<std::string> kSimulationKeys = {
    "simulation.seed", "simulation.methods",  "online.max_lead", "online.step",
    "online.tol",      "online.timeout",      "guidance.target", "drilling.point",
    "drilling.spread", "drilling.workpieces", "human.model"};
const SectionKeys kSimSections = {{"subject",
                                   {{"field", "body_mass", "shoulder", "yaw", "height"},
                                    "a subject has field, body_mass, shoulder, yaw, height"}},
                                  {"start", {{"q"}, "a start has q"}}};

}  // namespace

namespace sim_keys {

// docs/configs.md, "Simulation configs": the shared keys, then the scenario's own.
std::vector<config::KeySpec> make_table() {
  using config::closed, config::open_lo;
  using enum config::KeyType;
  std::vector<config::KeySpec> t = shared_sim_key_specs();
  t.insert(t.end(), {
      closed("simulation.seed", Integer, 0, 4611686018427387904.0, ""),
      closed("online.max_lead", Real, 0.0, 10.0, "rad"),
      open_lo(closed("online.step", Real, 0.0, 0.1, "rad")),
      open_lo(closed("online.tol", Real, 0.0, 1.0, "rad")),
      open_lo(closed("online.timeout", Real, 0.0, 120.0, "s")),
      closed("guidance.target", RealList, -10.0, 10.0, "rad"),
      closed("drilling.point", RealList, -2.0, 2.0, "m"),
      closed("drilling.spread", Real, 0.0, 0.5, "m"),
      closed("drilling.workpieces", Integer, 1, 1000, ""),
      closed("subject.*.body_mass", Real, 20.0, 300.0, "kg"),
      closed("subject.*.shoulder", RealList, -10.0, 10.0, "m"),
      closed("subject.*.yaw", Real, -10.0, 10.0, "rad"),
      closed("subject.*.height", Real, 0.5, 2.5, "m"),
      closed("start.*.q", RealList, -10.0, 10.0, "rad"),
  });
  return t;
}

}  // namespace sim_keys

std::span<const config::KeySpec> sim_config_key_specs() {
  static const std::vector<config::KeySpec> table = sim_keys::make_table();
  return table;
}

namespace {

// The scenario, the human model and its intent.
std::optional<Error> read_scenario(const SimConfigValues& v, SimConfig& c) {
  auto text = [&](const std::string& key) { return std::string(config::trim(v.value(key))); };
  if (v.has("simulation.scenario")) {
    c.scenario = text("simulation.scenario");
    if (c.scenario != "guidance" && c.scenario != "drilling")
      return v.bad("simulation.scenario", "expected guidance, drilling or cocarrying");
  }
  if (v.has("human.model")) {
    const std::string model = text("human.model");
    using fields::PlanarArm2, fields::UpperLimb4;
    if (!fields::is_model<UpperLimb4>(model) && !fields::is_model<PlanarArm2>(model))
      return v.bad("human.model", std::string("expected ") + std::string(UpperLimb4::kName) +
                                      " or " + std::string(PlanarArm2::kName));
    c.planar_human = fields::is_model<PlanarArm2>(model);
  }
  if (c.planar_human && c.scenario != "guidance")
    return v.bad("human.model", "the 2-DoF human runs the guidance scenario only");
  return std::nullopt;
}

// A posture key into `out`: four joints (rad), or the 2-DoF human's two planar joints.
std::optional<Error> read_posture(const SimConfigValues& v, const SimConfig& c,
                                  const std::string& key, sim::Vector4& out) {
  if (!c.planar_human) return v.vec(key, out);
  if (!v.has(key)) return std::nullopt;
  Eigen::Vector2d p;
  if (auto e = v.vec(key, p)) return e;
  out = sim::limb_from_planar(p);
  return std::nullopt;
}

// The model options every trial shares, the task's keys.
std::optional<Error> read_options(const SimConfigValues& v, SimConfig& c) {
  // The 2-DoF human's default target: the paper's planar q_opt = (pi/4, -pi/3) (section V-A).
  if (c.planar_human)
    c.target = sim::limb_from_planar(Eigen::Vector2d(0.7853981633974483, -1.0471975511965976));
  sim::TrialSpec& b = c.base;
  b.robot_seed << 0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966,
      0.7853981633974483;
  if (auto e = read_shared_sim_keys(
          v, {c.grid_points, b.start_delay, b.hold_time, b.human, c.population, b.plant, b.impedance,
              b.robot_seed, b.ptp, b.csef.potential.step, b.csef.timing.max_joint_speed, b.design}))
    return e;
  for (auto e : {v.integer("simulation.seed", c.seed),
                 read_posture(v, c, "guidance.target", c.target),
                 v.vec("drilling.point", c.drill_point),
                 v.real("drilling.spread", c.drill_spread),
                 v.integer("drilling.workpieces", c.workpieces),
                 v.real("online.max_lead", b.online_max_ahead),
                 v.real("online.step", b.online_step),
                 v.real("online.tol", b.online_tol),
                 v.real("online.timeout", b.online_timeout)}) {
    if (e) return e;
  }
  return std::nullopt;
}

std::optional<Error> read_robot(const SimConfigValues& v, SimConfig& c) {
  return read_robot_keys(v, c.base.robot_model, c.base.impedance);
}

// simulation.methods: what every trial runs, in this order.
std::optional<Error> read_methods(const SimConfigValues& v, SimConfig& c) {
  if (v.has("simulation.methods")) {
    c.methods.clear();
    std::stringstream list(v.value("simulation.methods"));
    for (std::string item; std::getline(list, item, ',');) {
      const std::string name(config::trim(item));
      const sim::Method m = name == "csef"     ? sim::Method::Csef
                            : name == "ptp"    ? sim::Method::Ptp
                            : name == "online" ? sim::Method::CsefOnline
                                               : static_cast<sim::Method>(-1);
      if (static_cast<int>(m) < 0) return v.bad("simulation.methods", "expected csef, ptp, online");
      if (std::find(c.methods.begin(), c.methods.end(), m) != c.methods.end())
        return v.bad("simulation.methods", "names '" + name + "' twice");
      c.methods.push_back(m);
    }
    if (c.methods.empty()) return v.bad("simulation.methods", "names no method");
  }
  if (c.planar_human &&
      std::find(c.methods.begin(), c.methods.end(), sim::Method::CsefOnline) != c.methods.end())
    return v.bad("simulation.methods", "online needs human.model = upper_limb4");
  return std::nullopt;
}

// [subject.NAME]: each subject's CSEF bake config (relative to the config) and body.
std::optional<Error> read_subjects(const SimConfigValues& v, SimConfig& c) {
  const std::string& path = v.path();
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const std::vector<std::string> subjects = v.names("subject");
  if (subjects.empty()) return make_error(path + ": no [subject.<name>] section");
  const std::string model(c.planar_human ? fields::PlanarArm2::kName : fields::UpperLimb4::kName);
  for (const std::string& name : subjects) {
    SimSubject s;
    s.name = name;
    const std::string k = "subject." + name + ".";
    if (!v.has(k + "field"))
      return make_error(path + ": missing " + k + "field (the subject's CSEF bake config)");
    Result<baker::BakeJob> f =
        config::load_bake_config((dir / std::string(config::trim(v.value(k + "field")))).string());
    if (!f) return make_error(path + ": " + k + "field: " + f.error());
    if (f->kind != "csef" || f->model != model)
      return v.bad(k + "field", "needs a kind = csef, model = " + model + " bake config" +
                                    (c.planar_human ? " (human.model = planar2)" : ""));
    if (f->arms.size() != 1) return v.bad(k + "field", "needs a single arm (right or left)");
    s.field = std::move(f.value());
    if (v.has(k + "height") && !c.planar_human)
      return v.bad(k + "height", "only with human.model = planar2 (else the field sizes the arm)");
    for (auto e :
         {v.real(k + "body_mass", s.body_mass), v.vec(k + "shoulder", s.shoulder),
          v.real(k + "yaw", s.yaw), v.real(k + "height", s.height)}) {
      if (e) return e;
    }
    c.subjects.push_back(std::move(s));
  }
  return std::nullopt;
}

}  // namespace

Result<SimConfig> load_sim_config(const std::string& path) {
  // Regular files of bounded size only, as every config (csef/config/text_file.hpp).
  Result<SimConfigValues> read =
      SimConfigValues::read(path, kSimulationKeys, kSimSections, sim_config_key_specs());
  if (!read) return make_error(read.error());
  const SimConfigValues& v = read.value();
  SimConfig c;
  c.path = path;
  for (auto step : {read_scenario, read_options, read_robot, read_methods, read_subjects})
    if (std::optional<Error> e = step(v, c)) return *e;
  const std::vector<std::string> starts = v.names("start");
  if (starts.empty()) return make_error(path + ": no [start.<name>] section");
  for (const std::string& name : starts) {
    SimStart s;
    s.name = name;
    if (auto e = read_posture(v, c, "start." + name + ".q", s.q)) return *e;
    c.starts.push_back(s);
  }
  return c;
}

}  // namespace csef::study
