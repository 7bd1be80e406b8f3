#include "csef/study/experiment_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>

#include "csef/config/key_spec.hpp"
#include "csef/config/parse.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/config/text_file.hpp"

namespace csef::study {

namespace {

// Keys outside [case.*]; each maps to the option it sets below.
const std::set<std::string> kExperimentKeys = {
    "fields.csef",      "fields.tsef",         "random.count",       "random.seed",
    "timing.repeats",   "csef.w_goal",         "csef.w_grad",        "csef.w_noise",
    "csef.goal_radius", "csef.step",           "csef.seed",          "csef.tol_m",
    "csef.tol_rad",     "csef.max_iterations", "tsef.lambda",        "tsef.max_expansions",
    "tsef.jump_rad",    "ptp.waypoints",       "ptp.max_hand_speed", "ptp.min_duration",
    "ptp.jump_rad",     "metrics.target_m",    "metrics.jump_rad"};
const std::set<std::string> kCaseKeys = {"start", "target", "label"};

}  // namespace

namespace experiment_keys {

using config::closed, config::open_lo;
using enum config::KeyType;
constexpr double kSeedMax = 4611686018427387904.0;  // 2^62

// docs/configs.md, "Experiment configs": one row per numeric key there.
const config::KeySpec kKeys[] = {
    closed("random.count", Integer, 0, 1000000, ""),
    closed("random.seed", Integer, 0, kSeedMax, ""),
    closed("timing.repeats", Integer, 1, 1000, ""),
    open_lo(closed("csef.w_goal", Real, 0.0, 1000.0, "")),
    closed("csef.w_grad", Real, 0.0, 1000.0, ""),
    closed("csef.w_noise", Real, 0.0, 1000.0, ""),
    open_lo(closed("csef.goal_radius", Real, 0.0, 10.0, "rad")),
    open_lo(closed("csef.step", Real, 0.0, 1.0, "rad")),
    closed("csef.seed", Integer, 0, kSeedMax, ""),
    open_lo(closed("csef.tol_m", Real, 0.0, 1.0, "m")),
    open_lo(closed("csef.tol_rad", Real, 0.0, 1.0, "rad")),
    closed("csef.max_iterations", Integer, 1, 1000000, ""),
    closed("tsef.lambda", Real, 0.0, 1000.0, "m/rad"),
    closed("tsef.max_expansions", Integer, 1, 100000000, ""),
    open_lo(closed("tsef.jump_rad", Real, 0.0, 10.0, "rad")),
    closed("ptp.waypoints", Integer, 2, 1000000, ""),
    closed("ptp.max_hand_speed", Real, 0.01, 10.0, "m/s"),
    closed("ptp.min_duration", Real, 0.0, 600.0, "s"),
    open_lo(closed("ptp.jump_rad", Real, 0.0, 10.0, "rad")),
    open_lo(closed("metrics.target_m", Real, 0.0, 1.0, "m")),
    open_lo(closed("metrics.jump_rad", Real, 0.0, 10.0, "rad")),
    closed("case.*.start", RealList, -10.0, 10.0, "rad"),
    closed("case.*.target", RealList, -100.0, 100.0, "m"),
};

const config::KeySpec& spec(const std::string& key) {
  return config::key_spec_or_refusal(kKeys, key);
}

}  // namespace experiment_keys

std::span<const config::KeySpec> experiment_config_key_specs() noexcept {
  return experiment_keys::kKeys;
}

namespace {

bool same(const fields::JointVector& a, const fields::JointVector& b) {
  return a.size() == b.size() && (a.size() == 0 || (a - b).cwiseAbs().maxCoeff() == 0.0);
}

// "" when the two bake configs describe the same arm and field; else the key that differs.
std::string mismatch(const baker::BakeJob& a, const baker::BakeJob& b) {
  if (a.model != b.model) return "field.model";
  if (a.subject.height != b.subject.height || a.subject.upper_arm != b.subject.upper_arm ||
      a.subject.forearm != b.subject.forearm)
    return "subject.height/upper_arm/forearm";
  if (a.arms != b.arms) return "subject.arm";
  if (a.subject.lower.has_value() != b.subject.lower.has_value() ||
      a.subject.upper.has_value() != b.subject.upper.has_value() ||
      (a.subject.lower && !same(*a.subject.lower, *b.subject.lower)) ||
      (a.subject.upper && !same(*a.subject.upper, *b.subject.upper)))
    return "subject.lower/upper";
  const fields::Region &ra = a.csef.region, &rb = b.csef.region;
  if (a.region_from_assessor() != b.region_from_assessor() || ra.kind != rb.kind)
    return "task.region";
  if (ra.kind != fields::RegionKind::Box &&
      (!same(ra.center, rb.center) || ra.epsilon != rb.epsilon))
    return "task.q_opt/epsilon";
  if (ra.kind == fields::RegionKind::Box &&
      (!same(ra.lower, rb.lower) || !same(ra.upper, rb.upper)))
    return "task.box_lower/box_upper";
  if (!same(a.csef.weights, b.csef.weights)) return "task.weights";
  if (a.csef.signed_inside != b.csef.signed_inside) return "field.signed";
  return "";
}

// The config's keys and values, and the one-line error for a bad value.
struct ExperimentValues {
  std::string path;
  std::map<std::string, std::string> values;
  std::vector<std::string> case_order;  // the [case.NAME] sections in file order
  bool has(const std::string& key) const { return values.count(key) != 0; }
  const std::string& at(const std::string& key) const { return values.at(key); }
  Error bad(const std::string& key, const std::string& why) const {
    return config::key_error(path, key, values.at(key), why);
  }
  // The key, when given, checked against its range (experiment_config_key_specs) into out.
  std::optional<Error> real(const char* key, double& out) const {
    if (!has(key)) return std::nullopt;
    Result<double> v = config::check_real(experiment_keys::spec(key), at(key));
    if (!v) return bad(key, v.error());
    out = v.value();
    return std::nullopt;
  }
  template <class Int>
  std::optional<Error> integer(const char* key, Int& out) const {
    if (!has(key)) return std::nullopt;
    Result<long long> v = config::check_integer(experiment_keys::spec(key), at(key));
    if (!v) return bad(key, v.error());
    out = static_cast<Int>(v.value());
    return std::nullopt;
  }
  Result<std::vector<double>> reals(const std::string& key, const std::string& pattern) const {
    Result<std::vector<double>> v =
        config::check_real_list(experiment_keys::spec(pattern), at(key));
    if (!v) return bad(key, v.error());
    return v;
  }
};

// Every key once, and only known ones.
Result<ExperimentValues> read_experiment_values(const std::string& path) {
  // Regular files of bounded size only, as every config (csef/config/text_file.hpp).
  Result<std::vector<std::pair<std::string, std::string>>> read = config::read_config_entries(path);
  if (!read) return make_error(read.error());
  ExperimentValues v;
  v.path = path;
  for (const auto& [key, value] : read.value()) {
    if (v.has(key)) return make_error(path + ": key '" + key + "' given more than once");
    if (key.rfind("case.", 0) == 0) {
      const std::size_t dot = key.rfind('.');
      const std::string name = key.substr(5, dot - 5), field = key.substr(dot + 1);
      if (dot <= 5 || name.empty() || !kCaseKeys.count(field))
        return make_error(path + ": unknown key '" + key + "' (a case has start, target, label)");
      if (std::find(v.case_order.begin(), v.case_order.end(), name) == v.case_order.end())
        v.case_order.push_back(name);
    } else if (!kExperimentKeys.count(key)) {
      return make_error(path + ": unknown key '" + key + "'");
    }
    v.values[key] = value;
  }
  return v;
}

// fields.csef and fields.tsef: two bake configs of the same arm and field.
std::optional<Error> read_fields(const ExperimentValues& v, ExperimentConfig& c) {
  const std::filesystem::path dir = std::filesystem::path(v.path).parent_path();
  for (const char* key : {"fields.csef", "fields.tsef"}) {
    if (!v.has(key))
      return make_error(v.path + ": missing " + key + " (the bake config of the " +
                        (std::string(key) == "fields.csef" ? "CSEF" : "TSEF") + ")");
    const std::string file = (dir / std::string(config::trim(v.at(key)))).string();
    Result<baker::BakeJob> b = config::load_bake_config(file);
    if (!b) return make_error(v.path + ": " + key + ": " + b.error());
    const std::string want = std::string(key) == "fields.csef" ? "csef" : "tsef";
    if (b->kind != want) return v.bad(key, "field.kind is " + b->kind + ", need " + want);
    (want == "csef" ? c.csef : c.tsef) = std::move(b.value());
  }
  if (const std::string m = mismatch(c.csef, c.tsef); !m.empty())
    return make_error(v.path + ": fields.csef and fields.tsef differ in " + m +
                      " (mismatched files: both must describe the same arm and field)");
  return std::nullopt;
}

// The planners' and metrics' options.
std::optional<Error> read_planner_options(const ExperimentValues& v, ExperimentConfig& c) {
  planner::PotentialOptions& pf = c.case2.potential;
  for (auto e : {v.integer("random.count", c.random_cases),
                 v.integer("random.seed", c.seed),
                 v.integer("timing.repeats", c.timing_repeats),
                 v.real("csef.w_goal", pf.w_goal),
                 v.real("csef.w_grad", pf.w_grad),
                 v.real("csef.w_noise", pf.w_noise),
                 v.real("csef.goal_radius", pf.goal_radius),
                 v.real("csef.step", pf.step),
                 v.integer("csef.seed", pf.seed),
                 v.real("csef.tol_m", c.case2.tol_m),
                 v.real("csef.tol_rad", c.case2.tol_rad),
                 v.integer("csef.max_iterations", c.case2.max_iterations),
                 v.real("tsef.lambda", c.tsef_planner.search.lambda),
                 v.integer("tsef.max_expansions", c.tsef_planner.search.max_expansions),
                 v.real("tsef.jump_rad", c.tsef_planner.jump_rad),
                 v.integer("ptp.waypoints", c.ptp.waypoints),
                 v.real("ptp.max_hand_speed", c.ptp.max_hand_speed),
                 v.real("ptp.min_duration", c.ptp.min_duration),
                 v.real("ptp.jump_rad", c.ptp.jump_rad),
                 v.real("metrics.target_m", c.tolerances.target_m),
                 v.real("metrics.jump_rad", c.tolerances.jump_rad)})
    if (e) return e;
  return std::nullopt;
}

// [case.NAME]: a start posture of the model's joints (rad) and a target point (m).
std::optional<Error> read_cases(const ExperimentValues& v, const fields::ModelEntry& model,
                                ExperimentConfig& c) {
  const int dof = model.dof, task_dim = model.task_dim;
  for (const std::string& name : v.case_order) {
    PlanCase pc;
    pc.name = name;
    const std::string base = "case." + name + ".";
    for (const char* field : {"start", "target"})
      if (!v.has(base + field))
        return make_error(v.path + ": missing " + base + field + " ([case." + name +
                          "] needs a start posture (rad) and a target point (m))");
    Result<std::vector<double>> s = v.reals(base + "start", "case.*.start");
    if (!s) return Error{s.error()};
    if (static_cast<int>(s->size()) != dof)
      return v.bad(base + "start", std::to_string(s->size()) + " joints, model " + c.csef.model +
                                       " has " + std::to_string(dof));
    Result<std::vector<double>> t = v.reals(base + "target", "case.*.target");
    if (!t) return Error{t.error()};
    if (static_cast<int>(t->size()) != task_dim)
      return v.bad(base + "target", std::to_string(t->size()) + " coordinates, need " +
                                        std::to_string(task_dim) + " (m)");
    pc.start = fields::to_joint_vector(*s);
    pc.target = fields::TaskVector(task_dim);
    for (int i = 0; i < task_dim; ++i) pc.target[i] = (*t)[static_cast<std::size_t>(i)];
    if (v.has(base + "label")) pc.label = std::string(config::trim(v.at(base + "label")));
    c.cases.push_back(std::move(pc));
  }
  return std::nullopt;
}

}  // namespace

Result<ExperimentConfig> load_experiment_config(const std::string& path) {
  Result<ExperimentValues> read = read_experiment_values(path);
  if (!read) return make_error(read.error());
  const ExperimentValues& v = *read;
  ExperimentConfig c;
  c.path = path;
  if (auto e = read_fields(v, c)) return *e;
  // The bake config reader accepts registered models only, so the entry exists.
  const fields::ModelEntry* model = fields::find_model(c.csef.model);
  if (!model) return v.bad("fields.csef", "model " + c.csef.model + " is not registered");
  if (auto e = read_planner_options(v, c)) return *e;
  if (auto e = read_cases(v, *model, c)) return *e;
  return c;
}

}  // namespace csef::study
