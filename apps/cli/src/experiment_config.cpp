#include "csef/cli/experiment_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

#include "csef/cli/parse.hpp"
#include "csef/config/text_file.hpp"

namespace csef::cli {

namespace {

// Keys outside [case.*]; each maps to the option it sets below.
const std::set<std::string> kKeys = {
    "fields.csef",      "fields.tsef",         "random.count",       "random.seed",
    "timing.repeats",   "csef.w_goal",         "csef.w_grad",        "csef.w_noise",
    "csef.goal_radius", "csef.step",           "csef.seed",          "csef.tol_m",
    "csef.tol_rad",     "csef.max_iterations", "tsef.lambda",        "tsef.max_expansions",
    "tsef.jump_rad",    "ptp.waypoints",       "ptp.max_hand_speed", "ptp.min_duration",
    "ptp.jump_rad",     "metrics.target_m",    "metrics.jump_rad"};
const std::set<std::string> kCaseKeys = {"start", "target", "label"};

bool same(const fields::JointVector& a, const fields::JointVector& b) {
  return a.size() == b.size() && (a.size() == 0 || (a - b).cwiseAbs().maxCoeff() == 0.0);
}

// "" when the two bake configs describe the same arm and field; else the key that differs.
std::string mismatch(const BakeConfig& a, const BakeConfig& b) {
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

}  // namespace

Result<ExperimentConfig> load_experiment_config(const std::string& path) {
  // Regular files of bounded size only, as every config (csef/config/text_file.hpp).
  Result<std::vector<std::pair<std::string, std::string>>> read = config::read_config_entries(path);
  if (!read) return make_error(read.error());
  const std::vector<std::pair<std::string, std::string>>& entries = read.value();
  ExperimentConfig c;
  c.path = path;
  std::map<std::string, std::string> values;
  std::vector<std::string> case_order;
  for (const auto& [key, value] : entries) {
    if (values.count(key)) return make_error(path + ": key '" + key + "' given more than once");
    if (key.rfind("case.", 0) == 0) {
      const std::size_t dot = key.rfind('.');
      const std::string name = key.substr(5, dot - 5), field = key.substr(dot + 1);
      if (dot <= 5 || name.empty() || !kCaseKeys.count(field))
        return make_error(path + ": unknown key '" + key + "' (a case has start, target, label)");
      if (std::find(case_order.begin(), case_order.end(), name) == case_order.end())
        case_order.push_back(name);
    } else if (!kKeys.count(key)) {
      return make_error(path + ": unknown key '" + key + "'");
    }
    values[key] = value;
  }
  auto bad = [&](const std::string& key, const std::string& why) {
    return make_error(path + ": " + key + " = '" + std::string(trim(values.at(key))) + "': " + why);
  };

  // The two fields.
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  for (const char* key : {"fields.csef", "fields.tsef"}) {
    if (!values.count(key))
      return make_error(path + ": missing " + key + " (the bake config of the " +
                        (std::string(key) == "fields.csef" ? "CSEF" : "TSEF") + ")");
    const std::string file = (dir / std::string(trim(values.at(key)))).string();
    Result<BakeConfig> b = load_bake_config(file);
    if (!b) return make_error(path + ": " + key + ": " + b.error());
    const std::string want = std::string(key) == "fields.csef" ? "csef" : "tsef";
    if (b->kind != want) return bad(key, "field.kind is " + b->kind + ", need " + want);
    (want == "csef" ? c.csef : c.tsef) = std::move(b.value());
  }
  if (const std::string m = mismatch(c.csef, c.tsef); !m.empty())
    return make_error(path + ": fields.csef and fields.tsef differ in " + m +
                      " (mismatched files: both must describe the same arm and field)");
  const int dof = c.csef.model == "planar2" ? 2 : 4;
  const int task_dim = c.csef.model == "planar2" ? 2 : 3;

  // Options.
  auto real = [&](const char* key, double& out, double lo, bool open_lo) -> std::optional<Error> {
    if (!values.count(key)) return std::nullopt;
    Result<double> v = parse_real(values.at(key));
    if (!v) return bad(key, v.error());
    if (open_lo ? !(v.value() > lo) : !(v.value() >= lo))
      return bad(key, std::string("must be ") + (open_lo ? "> " : ">= ") + std::to_string(lo));
    out = v.value();
    return std::nullopt;
  };
  auto integer = [&](const char* key, auto& out, long long lo,
                     long long hi) -> std::optional<Error> {
    if (!values.count(key)) return std::nullopt;
    Result<long long> v = parse_integer(values.at(key), lo, hi);
    if (!v) return bad(key, v.error());
    out = static_cast<std::remove_reference_t<decltype(out)>>(v.value());
    return std::nullopt;
  };
  planner::PotentialOptions& pf = c.case2.potential;
  for (auto e : {integer("random.count", c.random_cases, 0, 1000000),
                 integer("random.seed", c.seed, 0, 1ll << 62),
                 integer("timing.repeats", c.timing_repeats, 1, 1000),
                 real("csef.w_goal", pf.w_goal, 0.0, true),
                 real("csef.w_grad", pf.w_grad, 0.0, false),
                 real("csef.w_noise", pf.w_noise, 0.0, false),
                 real("csef.goal_radius", pf.goal_radius, 0.0, true),
                 real("csef.step", pf.step, 0.0, true),
                 integer("csef.seed", pf.seed, 0, 1ll << 62),
                 real("csef.tol_m", c.case2.tol_m, 0.0, true),
                 real("csef.tol_rad", c.case2.tol_rad, 0.0, true),
                 integer("csef.max_iterations", c.case2.max_iterations, 1, 100000000),
                 real("tsef.lambda", c.tsef_planner.search.lambda, 0.0, false),
                 integer("tsef.max_expansions", c.tsef_planner.search.max_expansions, 1, 1ll << 40),
                 real("tsef.jump_rad", c.tsef_planner.jump_rad, 0.0, true),
                 integer("ptp.waypoints", c.ptp.waypoints, 2, 1000000),
                 real("ptp.max_hand_speed", c.ptp.max_hand_speed, 0.0, true),
                 real("ptp.min_duration", c.ptp.min_duration, 0.0, false),
                 real("ptp.jump_rad", c.ptp.jump_rad, 0.0, true),
                 real("metrics.target_m", c.tolerances.target_m, 0.0, true),
                 real("metrics.jump_rad", c.tolerances.jump_rad, 0.0, true)})
    if (e) return *e;

  // Cases.
  for (const std::string& name : case_order) {
    PlanCase pc;
    pc.name = name;
    const std::string base = "case." + name + ".";
    for (const char* field : {"start", "target"})
      if (!values.count(base + field))
        return make_error(path + ": missing " + base + field + " ([case." + name +
                          "] needs a start posture (rad) and a target point (m))");
    Result<std::vector<double>> s = parse_real_list(values.at(base + "start"));
    if (!s) return bad(base + "start", s.error());
    if (static_cast<int>(s->size()) != dof)
      return bad(base + "start", std::to_string(s->size()) + " joints, model " + c.csef.model +
                                     " has " + std::to_string(dof));
    Result<std::vector<double>> t = parse_real_list(values.at(base + "target"));
    if (!t) return bad(base + "target", t.error());
    if (static_cast<int>(t->size()) != task_dim)
      return bad(base + "target", std::to_string(t->size()) + " coordinates, need " +
                                      std::to_string(task_dim) + " (m)");
    pc.start = fields::to_joint_vector(*s);
    pc.target = fields::TaskVector(task_dim);
    for (int i = 0; i < task_dim; ++i) pc.target[i] = (*t)[static_cast<std::size_t>(i)];
    if (values.count(base + "label")) pc.label = std::string(trim(values.at(base + "label")));
    c.cases.push_back(std::move(pc));
  }
  return c;
}

}  // namespace csef::cli
