#include "csef/config/bake_config.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>

#include <boost/program_options.hpp>

#include "csef/config/key_spec.hpp"
#include "csef/config/parse.hpp"
#include "csef/config/program_options_error.hpp"
#include "csef/config/text_file.hpp"

namespace csef::config {
namespace po = boost::program_options;

namespace {

bool rula_model(const fields::ModelEntry& e) { return e.rula; }

bool sided_model(const fields::ModelEntry& e) { return e.has_sides; }

// Every key a bake config may hold, as "section.key". Unknown keys are errors, so a typo
// never silently falls back to a default.
const char* const kKeys[] = {
    "field.kind",      "field.model",    "field.signed",
    "subject.name",    "subject.height", "subject.upper_arm", "subject.forearm",
    "subject.arm",     "subject.lower",  "subject.upper",
    "task.name",       "task.preset",    "task.region",       "task.q_opt",
    "task.epsilon",    "task.weights",   "task.box_lower",    "task.box_upper",
    "task.assessor",   "task.tau",       "task.targets",
    "assessor.abduction_threshold_deg", "assessor.shoulder_half_width", "assessor.side_threshold",
    "assessor.shoulder_raised", "assessor.arm_supported", "assessor.wrist", "assessor.wrist_twist",
    "assessor.muscle_use", "assessor.force", "assessor.neck", "assessor.trunk", "assessor.legs",
    "grid.points",     "grid.store_gradient", "grid.spacing", "task.p0",
    "output.file",     "output.octomap", "output.quantize_error",
};

class Reader {
 public:
  Reader(std::string path, std::map<std::string, std::string> values)
      : path_(std::move(path)), values_(std::move(values)) {}

  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::string& raw(const std::string& key) const { return values_.at(key); }

  Error bad(const std::string& key, const std::string& why) const {
    return key_error(path_, key, raw(key), why);
  }
  // The numeric key's range (key_spec.hpp: bake_config_key_specs, docs/configs.md).
  static const KeySpec& spec(const std::string& key) {
    return key_spec_or_refusal(bake_config_key_specs(), key);
  }
  // A numeric key (present) checked against its range: the value, or the key's one line.
  Result<double> real(const std::string& key) const {
    return own(key, check_real(spec(key), raw(key)));
  }
  Result<long long> integer(const std::string& key) const {
    return own(key, check_integer(spec(key), raw(key)));
  }
  Result<std::vector<double>> reals(const std::string& key) const {
    return own(key, check_real_list(spec(key), raw(key)));
  }
  Result<std::vector<int>> integers(const std::string& key) const {
    return own(key, check_integer_list(spec(key), raw(key)));
  }
  Error missing(const std::string& key, const std::string& why) const {
    return make_error(path_ + ": missing " + key + " (" + why + ")");
  }
  const std::string& path() const { return path_; }

 private:
  template <class T>
  Result<T> own(const std::string& key, Result<T> v) const {
    if (!v) return bad(key, v.error());
    return v;
  }
  std::string path_;
  std::map<std::string, std::string> values_;
};

// A numeric key, when present, checked against its range into `out`; false and err set when
// it is not a number in its range.
template <class T>
bool read_number(const Reader& r, const std::string& key, T& out, std::optional<Error>& err) {
  if (!r.has(key)) return true;
  if constexpr (std::is_integral_v<T>) {
    Result<long long> v = r.integer(key);
    if (!v) return err = Error{v.error()}, false;
    out = static_cast<T>(*v);
  } else {  // double or std::optional<double>
    Result<double> v = r.real(key);
    if (!v) return err = Error{v.error()}, false;
    out = *v;
  }
  return true;
}

// Parses key with `parse` into `out` when present; returns false and sets err on failure.
template <class T, class Parse>
bool read(const Reader& r, const std::string& key, T& out, Parse parse, std::optional<Error>& err) {
  if (!r.has(key)) return true;
  auto v = parse(r.raw(key));
  if (!v) {
    err = r.bad(key, v.error());
    return false;
  }
  out = v.value();
  return true;
}

// The [assessor] section and task.assessor / task.tau. Keys of an assessor are errors when
// the region is not an assessor's, so a config never carries settings that do nothing.
std::optional<Error> read_assessor(const Reader& r, baker::BakeJob& c) {
  static const char* const keys[] = {
      "task.assessor", "task.tau", "assessor.abduction_threshold_deg",
      "assessor.shoulder_half_width", "assessor.side_threshold", "assessor.shoulder_raised",
      "assessor.arm_supported", "assessor.wrist", "assessor.wrist_twist", "assessor.muscle_use",
      "assessor.force", "assessor.neck", "assessor.trunk", "assessor.legs"};
  const bool needs = c.assessor.has_value() || c.q_opt_from_assessor;
  for (const char* key : keys)
    if (r.has(key) && !needs)
      return r.bad(key, "only used with task.region = assessor or task.q_opt = assessor");
  if (!needs) return std::nullopt;
  if (!fields::find_model(c.model)->rula)
    return r.bad("field.model", "the RULA assessor scores the 4-DoF upper limb only (use " +
                                    fields::model_names(rula_model) + ")");
  baker::AssessorRegion a;
  if (r.has("task.assessor") && std::string(trim(r.raw("task.assessor"))) != "rula")
    return r.bad("task.assessor", "unknown assessor (expected rula)");
  std::optional<Error> err;
  read_number(r, "task.tau", a.tau, err);
  if (err) return err;
  // The surrogate equals the discrete score on its plateaus, so at a whole tau the set
  // {score <= tau} has flat pieces of boundary that no sampling can locate.
  if (r.has("task.tau") && a.tau == std::round(a.tau))
    return r.bad("task.tau", "must not be a whole number: the RULA surrogate is flat at whole "
                             "scores, so the region's boundary would be undefined (use e.g. 2.5)");
  if (c.assessor && !r.has("task.tau"))
    return r.missing("task.tau", "the score threshold of the assessor's region");
  read_number(r, "assessor.abduction_threshold_deg", a.rula.abduction_threshold_deg, err) &&
      read_number(r, "assessor.shoulder_half_width", a.rula.shoulder_half_width_m, err) &&
      read_number(r, "assessor.side_threshold", a.rula.side_threshold_m, err) &&
      read(r, "assessor.shoulder_raised", a.rula.shoulder_raised, parse_bool, err) &&
      read(r, "assessor.arm_supported", a.rula.arm_supported, parse_bool, err);
  if (err) return err;
  read_number(r, "assessor.wrist", a.rula.wrist, err) &&
      read_number(r, "assessor.wrist_twist", a.rula.wrist_twist, err) &&
      read_number(r, "assessor.muscle_use", a.rula.muscle_use_a, err) &&
      read_number(r, "assessor.force", a.rula.force_a, err) &&
      read_number(r, "assessor.neck", a.rula.neck, err) &&
      read_number(r, "assessor.trunk", a.rula.trunk, err) &&
      read_number(r, "assessor.legs", a.rula.legs, err);
  if (err) return err;
  if (Result<void> v = fields::validate(a.rula); !v)
    return make_error(r.path() + ": [assessor]: " + v.error());
  c.assessor = a;  // also kept for q_opt = assessor with an analytic region
  return std::nullopt;
}

// The task-space keys: voxel size, shoulder origin, OctoMap output.
std::optional<Error> read_tsef(const Reader& r, baker::BakeJob& c) {
  const fields::ModelEntry& model = *fields::find_model(c.model);
  const auto task_dim = static_cast<std::size_t>(model.task_dim);
  if (r.has("grid.points")) return r.bad("grid.points", "a tsef grid is set by grid.spacing (m)");
  if (c.region_from_assessor())
    return r.bad("task.region", "a tsef needs an analytic region (point, ball or box); "
                                "use task.q_opt = assessor for the assessor's optimum");
  c.spacing = model.default_task_spacing;
  std::optional<Error> err;
  read_number(r, "grid.spacing", c.spacing, err);
  if (err) return err;
  c.p0.assign(task_dim, 0.0);
  if (r.has("task.p0")) {
    Result<std::vector<double>> p = r.reals("task.p0");
    if (!p) return Error{p.error()};
    if (p->size() != task_dim)
      return r.bad("task.p0", std::to_string(p->size()) + " coordinates, the task space of " +
                                  c.model + " has " + std::to_string(task_dim));
    c.p0 = *p;
  }
  c.octomap = task_dim == 3;
  read(r, "output.octomap", c.octomap, parse_bool, err);
  if (err) return err;
  if (c.octomap && task_dim != 3) return r.bad("output.octomap", "OctoMap trees are 3-D only");
  return std::nullopt;
}

// The config read and checked key by key into the job, without building its models (the
// callers below do: a check of the limits, or the full resolution).
Result<baker::BakeJob> read_bake_config(const std::string& path) {
  Result<std::string> content = read_config_text(path);
  if (!content) return make_error(content.error());
  baker::BakeJob c;
  c.path = path;
  c.text = std::move(content.value());

  po::options_description desc;
  for (const char* key : kKeys) desc.add_options()(key, po::value<std::string>());
  po::variables_map vm;
  try {
    std::istringstream text(c.text);
    po::store(po::parse_config_file(text, desc, /*allow_unregistered=*/false), vm);
  } catch (const po::unknown_option& e) {
    return make_error(path + ": unknown key '" + e.get_option_name() + "'");
  } catch (const po::multiple_occurrences& e) {
    return make_error(path + ": key '" + e.get_option_name() + "' given more than once");
  } catch (const po::error& e) {
    return make_error(path + ": " + program_options_message(e));
  }
  std::map<std::string, std::string> values;
  for (const auto& [k, v] : vm) values[k] = v.as<std::string>();
  const Reader r(path, values);
  std::optional<Error> err;

  auto word = [](const std::string& s) -> Result<std::string> {
    return std::string(trim(s));
  };
  read(r, "field.kind", c.kind, word, err);
  if (err) return *err;
  const std::optional<baker::FieldKind> field_kind = baker::field_kind_from_string(c.kind);
  if (!field_kind) return r.bad("field.kind", "unknown field kind (expected csef or tsef)");
  if (!r.has("field.model")) return r.missing("field.model", fields::model_names());
  c.model = std::string(trim(r.raw("field.model")));
  const fields::ModelEntry* model = fields::find_model(c.model);
  if (!model)
    return r.bad("field.model", "unknown model (expected " + fields::model_names() + ")");
  const int dof = model->dof;

  // Subject.
  read(r, "subject.name", c.subject.name, word, err);
  // Human dimensions: a range wide enough for any adult or child, narrow enough to catch a
  // unit slip (cm for m) or an absurd value (1e308) before it reaches the kinematics.
  read_number(r, "subject.height", c.subject.height, err) &&
      read_number(r, "subject.upper_arm", c.subject.upper_arm, err) &&
      read_number(r, "subject.forearm", c.subject.forearm, err);
  if (err) return *err;
  if (!model->sized_by_subject)
    for (const char* key : {"subject.height", "subject.upper_arm", "subject.forearm"})
      if (r.has(key))
        return r.bad(key, "only used with a model sized by the subject (" +
                              fields::model_names([](const fields::ModelEntry& e) {
                                return e.sized_by_subject;
                              }) +
                              ")");
  c.arms = {fields::Side::Right};
  if (r.has("subject.arm")) {
    const std::string arm(trim(r.raw("subject.arm")));
    if (arm == "right") c.arms = {fields::Side::Right};
    else if (arm == "left") c.arms = {fields::Side::Left};
    else if (arm == "both") c.arms = {fields::Side::Right, fields::Side::Left};
    else return r.bad("subject.arm", "expected right, left or both");
    if (arm == "both" && !model->has_sides)
      return r.bad("subject.arm", "both arms need model " + fields::model_names(sided_model));
  }
  c.subject.side = c.arms.front();
  for (const char* key : {"subject.lower", "subject.upper"}) {
    if (!r.has(key)) continue;
    Result<std::vector<double>> v = r.reals(key);
    if (!v) return Error{v.error()};
    if (static_cast<int>(v->size()) != dof)
      return r.bad(key, std::to_string(v->size()) + " entries, model " + c.model + " has " +
                            std::to_string(dof) + " joints");
    (std::string(key) == "subject.lower" ? c.subject.lower : c.subject.upper) = fields::to_joint_vector(*v);
  }
  // Limits inside their range may still cross (or cross the model's own): the key says so.
  if (r.has("subject.lower") || r.has("subject.upper")) {
    const std::string_view limits = "subject joint limits: ";
    Result<fields::ArmModel> m = model->from_subject(c.subject);
    if (!m && m.error().rfind(limits, 0) == 0)
      return r.bad(r.has("subject.upper") ? "subject.upper" : "subject.lower",
                   m.error().substr(limits.size()));
  }

  // Task: the paper's preset for the model, then explicit keys override.
  read(r, "task.name", c.task, word, err);
  c.csef = model->paper_csef();
  bool have_preset = false;
  if (r.has("task.preset")) {
    if (std::string(trim(r.raw("task.preset"))) != "paper")
      return r.bad("task.preset", "unknown preset (expected paper)");
    have_preset = true;
  }
  if (r.has("task.region")) {
    const std::string kind(trim(r.raw("task.region")));
    const std::optional<fields::RegionKind> k = fields::region_kind_from_string(kind);
    if (!k) return r.bad("task.region", "unknown region (expected point, ball, box or assessor)");
    c.csef.region.kind = *k;
    if (*k == fields::RegionKind::LevelSet) c.assessor = baker::AssessorRegion{};
  } else if (!have_preset) {
    return r.missing("task.region", "point, ball or box, or task.preset = paper");
  }
  auto vector_key = [&](const char* key, fields::JointVector& out) -> std::optional<Error> {
    if (!r.has(key)) return std::nullopt;
    Result<std::vector<double>> v = r.reals(key);
    if (!v) return Error{v.error()};
    if (static_cast<int>(v->size()) != dof)
      return r.bad(key, std::to_string(v->size()) + " entries, model " + c.model + " has " +
                            std::to_string(dof) + " joints");
    out = fields::to_joint_vector(*v);
    return std::nullopt;
  };
  if (r.has("task.q_opt") && std::string(trim(r.raw("task.q_opt"))) == "assessor") {
    if (!model->rula)
      return r.bad("task.q_opt", "q_opt from the assessor needs model " +
                                     fields::model_names(rula_model));
    c.q_opt_from_assessor = true;
  } else if (auto e = vector_key("task.q_opt", c.csef.region.center)) {
    return *e;
  }
  if (auto e = vector_key("task.weights", c.csef.weights)) return *e;
  if (auto e = vector_key("task.box_lower", c.csef.region.lower)) return *e;
  if (auto e = vector_key("task.box_upper", c.csef.region.upper)) return *e;
  read_number(r, "task.epsilon", c.csef.region.epsilon, err);
  if (err) return *err;
  const fields::RegionKind kind = c.csef.region.kind;
  // Keys of another region do nothing: an error, so a config never says what it does not do.
  if (r.has("task.epsilon") && kind != fields::RegionKind::Ball)
    return r.bad("task.epsilon", "only used with task.region = ball");
  for (const char* key : {"task.box_lower", "task.box_upper"})
    if (r.has(key) && kind != fields::RegionKind::Box)
      return r.bad(key, "only used with task.region = box");
  if (kind == fields::RegionKind::Box) {
    if (!r.has("task.box_lower") || !r.has("task.box_upper"))
      return r.missing("task.box_lower/task.box_upper", "a box region needs both corners");
    for (int i = 0; i < dof; ++i)
      if (c.csef.region.lower[i] > c.csef.region.upper[i])
        return r.bad("task.box_upper", "below task.box_lower on joint " + std::to_string(i + 1));
  }
  if (kind == fields::RegionKind::Ball && !have_preset && !r.has("task.epsilon") &&
      !c.region_from_assessor())
    return r.missing("task.epsilon", "a ball region needs its radius");
  if (kind != fields::RegionKind::Box && !have_preset && !r.has("task.q_opt") && !c.assessor)
    return r.missing("task.q_opt", "a point or ball region needs its centre");
  if (auto e = read_assessor(r, c)) return *e;
  if (r.has("task.targets")) {
    Result<std::vector<double>> t = r.reals("task.targets");
    const auto per = static_cast<std::size_t>(model->task_dim);
    if (!t) return Error{t.error()};
    if (t->size() % per != 0)
      return r.bad("task.targets", std::to_string(t->size()) + " numbers, need " +
                                       std::to_string(per) + " per target point (m)");
    c.targets = *t;
  }
  if (kind == fields::RegionKind::Point) c.csef.region.epsilon = 0.0;
  read(r, "field.signed", c.csef.signed_inside, parse_bool, err);
  if (err) return *err;

  // Grid.
  c.points.assign(static_cast<std::size_t>(dof), model->default_grid_points);
  if (r.has("grid.points")) {
    Result<std::vector<int>> p = r.integers("grid.points");
    if (!p) return Error{p.error()};
    if (p->size() == 1) p->assign(static_cast<std::size_t>(dof), p->front());
    if (static_cast<int>(p->size()) != dof)
      return r.bad("grid.points", std::to_string(p->size()) + " counts, model " + c.model +
                                      " has " + std::to_string(dof) + " joints");
    c.points = *p;
  }
  read(r, "grid.store_gradient", c.store_gradient, parse_bool, err);
  if (err) return *err;
  if (*field_kind == baker::FieldKind::Tsef) {
    if (auto e = read_tsef(r, c)) return *e;
  } else {
    for (const char* key : {"grid.spacing", "task.p0", "output.octomap"})
      if (r.has(key)) return r.bad(key, "only used with field.kind = tsef");
  }
  if (r.has("output.file")) c.output = std::string(trim(r.raw("output.file")));
  // The lossy mode (docs/formats.md); 0 is lossless.
  read_number(r, "output.quantize_error", c.quantize_error, err);
  if (err) return *err;
  return c;
}

}  // namespace

Result<baker::BakeJob> load_bake_config(const std::string& path) {
  Result<baker::BakeJob> c = read_bake_config(path);
  if (!c) return c;
  // The model's limits must be sane for the grid to span them.
  Result<fields::ModelInfo> m = baker::model_info(c.value());
  if (!m) return make_error(path + ": " + m.error());
  return c;
}

Result<baker::ResolvedJob> load_job(const std::string& path) {
  Result<baker::BakeJob> c = read_bake_config(path);
  if (!c) return make_error(c.error());
  // Resolving builds the first arm's model first: a model whose limits are not sane fails
  // with load_bake_config's "<path>: <error>".
  return baker::resolve_job(c.value());
}

}  // namespace csef::config
