#include "csef/cli/bake_config.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include <boost/program_options.hpp>

#include "csef/cli/parse.hpp"
#include "csef/fields/planar_arm.hpp"
#include "csef/fields/presets.hpp"

namespace csef::cli {
namespace po = boost::program_options;

fields::ArmSegments SubjectConfig::segments() const noexcept {
  fields::ArmSegments s = fields::ArmSegments::from_height(height);
  if (upper_arm) s.upper_arm = *upper_arm;
  if (forearm) s.forearm = *forearm;
  return s;
}

namespace {

// Every key a bake config may hold, as "section.key". Unknown keys are errors, so a typo
// never silently falls back to a default.
const char* const kKeys[] = {
    "field.kind",      "field.model",    "field.signed",
    "subject.name",    "subject.height", "subject.upper_arm", "subject.forearm",
    "subject.arm",     "subject.lower",  "subject.upper",
    "task.name",       "task.preset",    "task.region",       "task.q_opt",
    "task.epsilon",    "task.weights",   "task.box_lower",    "task.box_upper",
    "grid.points",     "grid.store_gradient",
    "output.file",
};

fields::JointVector to_joints(const std::vector<double>& v) {
  fields::JointVector j(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) j[static_cast<Eigen::Index>(i)] = v[i];
  return j;
}

class Reader {
 public:
  Reader(std::string path, std::map<std::string, std::string> values)
      : path_(std::move(path)), values_(std::move(values)) {}

  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::string& raw(const std::string& key) const { return values_.at(key); }

  Error bad(const std::string& key, const std::string& why) const {
    return make_error(path_ + ": " + key + " = '" + std::string(trim(raw(key))) + "': " + why);
  }
  Error missing(const std::string& key, const std::string& why) const {
    return make_error(path_ + ": missing " + key + " (" + why + ")");
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::string> values_;
};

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

}  // namespace

Result<BakeConfig> load_bake_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) return make_error(path + ": cannot open config file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  BakeConfig c;
  c.path = path;
  c.text = buffer.str();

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
    return make_error(path + ": " + e.what());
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
  if (c.kind != "csef") return r.bad("field.kind", "unknown field kind (expected csef)");
  if (!r.has("field.model")) return r.missing("field.model", "planar2 or upper_limb4");
  c.model = std::string(trim(r.raw("field.model")));
  if (c.model != "planar2" && c.model != "upper_limb4")
    return r.bad("field.model", "unknown model (expected planar2 or upper_limb4)");
  const int dof = c.model == "planar2" ? 2 : 4;

  // Subject.
  read(r, "subject.name", c.subject.name, word, err);
  auto positive = [](const std::string& s) -> Result<double> {
    Result<double> v = parse_real(s);
    if (v && !(v.value() > 0.0)) return make_error("must be positive");
    return v;
  };
  read(r, "subject.height", c.subject.height, positive, err) &&
      read(r, "subject.upper_arm", c.subject.upper_arm, positive, err) &&
      read(r, "subject.forearm", c.subject.forearm, positive, err);
  if (err) return *err;
  if (r.has("subject.arm")) {
    const std::string arm(trim(r.raw("subject.arm")));
    if (arm == "right") c.subject.side = fields::Side::Right;
    else if (arm == "left") c.subject.side = fields::Side::Left;
    else return r.bad("subject.arm", "expected right or left");
  }
  for (const char* key : {"subject.lower", "subject.upper"}) {
    if (!r.has(key)) continue;
    Result<std::vector<double>> v = parse_real_list(r.raw(key));
    if (!v) return r.bad(key, v.error());
    if (static_cast<int>(v->size()) != dof)
      return r.bad(key, std::to_string(v->size()) + " entries, model " + c.model + " has " +
                            std::to_string(dof) + " joints");
    (std::string(key) == "subject.lower" ? c.subject.lower : c.subject.upper) = to_joints(*v);
  }

  // Task: the paper's preset for the model, then explicit keys override.
  read(r, "task.name", c.task, word, err);
  c.csef = dof == 2 ? fields::paper_planar2_csef() : fields::paper_upper_limb4_csef();
  bool have_preset = false;
  if (r.has("task.preset")) {
    if (std::string(trim(r.raw("task.preset"))) != "paper")
      return r.bad("task.preset", "unknown preset (expected paper)");
    have_preset = true;
  }
  if (r.has("task.region")) {
    const std::string kind(trim(r.raw("task.region")));
    if (kind == "point") c.csef.region.kind = fields::RegionKind::Point;
    else if (kind == "ball") c.csef.region.kind = fields::RegionKind::Ball;
    else if (kind == "box") c.csef.region.kind = fields::RegionKind::Box;
    else return r.bad("task.region", "unknown region (expected point, ball or box)");
  } else if (!have_preset) {
    return r.missing("task.region", "point, ball or box, or task.preset = paper");
  }
  auto vector_key = [&](const char* key, fields::JointVector& out) -> std::optional<Error> {
    if (!r.has(key)) return std::nullopt;
    Result<std::vector<double>> v = parse_real_list(r.raw(key));
    if (!v) return r.bad(key, v.error());
    if (static_cast<int>(v->size()) != dof)
      return r.bad(key, std::to_string(v->size()) + " entries, model " + c.model + " has " +
                            std::to_string(dof) + " joints");
    out = to_joints(*v);
    return std::nullopt;
  };
  if (auto e = vector_key("task.q_opt", c.csef.region.center)) return *e;
  if (auto e = vector_key("task.weights", c.csef.weights)) return *e;
  if (auto e = vector_key("task.box_lower", c.csef.region.lower)) return *e;
  if (auto e = vector_key("task.box_upper", c.csef.region.upper)) return *e;
  auto non_negative = [](const std::string& s) -> Result<double> {
    Result<double> v = parse_real(s);
    if (v && v.value() < 0.0) return make_error("must be >= 0");
    return v;
  };
  read(r, "task.epsilon", c.csef.region.epsilon, non_negative, err);
  if (err) return *err;
  for (int i = 0; i < c.csef.weights.size(); ++i)
    if (!(c.csef.weights[i] > 0.0)) return r.bad("task.weights", "weights must be positive");
  const fields::RegionKind kind = c.csef.region.kind;
  if (kind == fields::RegionKind::Box) {
    if (!r.has("task.box_lower") || !r.has("task.box_upper"))
      return r.missing("task.box_lower/task.box_upper", "a box region needs both corners");
    for (int i = 0; i < dof; ++i)
      if (c.csef.region.lower[i] > c.csef.region.upper[i])
        return r.bad("task.box_upper", "below task.box_lower on joint " + std::to_string(i + 1));
  }
  if (kind == fields::RegionKind::Ball && !have_preset && !r.has("task.epsilon"))
    return r.missing("task.epsilon", "a ball region needs its radius");
  if (kind != fields::RegionKind::Box && !have_preset && !r.has("task.q_opt"))
    return r.missing("task.q_opt", "a point or ball region needs its centre");
  if (kind == fields::RegionKind::Point) c.csef.region.epsilon = 0.0;
  read(r, "field.signed", c.csef.signed_inside, parse_bool, err);
  if (err) return *err;

  // Grid.
  c.points.assign(static_cast<std::size_t>(dof), dof == 2 ? 181 : 33);
  if (r.has("grid.points")) {
    Result<std::vector<int>> p = parse_integer_list(r.raw("grid.points"), 2, 1 << 20);
    if (!p) return r.bad("grid.points", p.error());
    if (p->size() == 1) p->assign(static_cast<std::size_t>(dof), p->front());
    if (static_cast<int>(p->size()) != dof)
      return r.bad("grid.points", std::to_string(p->size()) + " counts, model " + c.model +
                                      " has " + std::to_string(dof) + " joints");
    c.points = *p;
  }
  read(r, "grid.store_gradient", c.store_gradient, parse_bool, err);
  if (err) return *err;
  if (r.has("output.file")) c.output = std::string(trim(r.raw("output.file")));

  // The model's limits must be sane for the grid to span them.
  Result<fields::ModelInfo> m = model_info(c);
  if (!m) return make_error(path + ": " + m.error());
  return c;
}

Result<fields::ModelInfo> model_info(const BakeConfig& c) {
  fields::ModelInfo info;
  if (c.model == "planar2") {
    info = fields::PlanarArm2().info();
  } else if (c.model == "upper_limb4") {
    info = fields::UpperLimb4(c.subject.segments(), c.subject.side).info();
  } else {
    return make_error("unknown model '" + c.model + "'");
  }
  if (c.subject.lower) info.lower = *c.subject.lower;
  if (c.subject.upper) info.upper = *c.subject.upper;
  for (int i = 0; i < info.dof; ++i)
    if (!(info.lower[i] < info.upper[i]))
      return make_error("subject joint limits: joint " + std::to_string(i + 1) +
                        " needs lower < upper");
  return info;
}

}  // namespace csef::cli
