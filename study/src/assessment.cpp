// assess(): the recording read and mapped (csef::motion), each frame graded (RULA, surrogate)
// and looked up in the field; Assessment::summary.
#include "csef/study/assessment.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "csef/fields/model_registry.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/attributes.hpp"
#include "csef/metadata/file_check.hpp"
#include "csef/metadata/tsef_file.hpp"
#include "csef/motion/recording_file.hpp"

namespace csef::study {
namespace {

std::string side_name(fields::Side s) { return std::string(fields::to_string(s)); }

// The field of one arm, loaded once.
struct FieldLookup {
  formats::FieldFile file;
  runtime::AnyGrid grid;
  fields::Side side = fields::Side::Right;
  bool task_space = false;  // kind tsef: looked up at the hand
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
};

// The field's arm must be the subject's: same segments and limits (else its values describe
// another person, and the assessment would mix two subjects without saying so).
Result<void> check_same_arm(const fields::UpperLimb4& field_arm, const fields::UpperLimb4& arm,
                            const std::string& path) {
  auto differs = [](double a, double b) { return std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b)); };
  std::ostringstream s;
  s << path << ": baked for ";
  if (differs(field_arm.segments().upper_arm, arm.segments().upper_arm) ||
      differs(field_arm.segments().forearm, arm.segments().forearm)) {
    s << "segments " << field_arm.segments().upper_arm << " m / " << field_arm.segments().forearm
      << " m, the subject has " << arm.segments().upper_arm << " m / " << arm.segments().forearm << " m";
    return make_error(s.str());
  }
  for (int j = 0; j < 4; ++j)
    if (differs(field_arm.info().lower[j], arm.info().lower[j]) ||
        differs(field_arm.info().upper[j], arm.info().upper[j])) {
      s << "other joint limits than the subject's (q" << j + 1 << ": [" << field_arm.info().lower[j]
        << ", " << field_arm.info().upper[j] << "] rad, the subject's [" << arm.info().lower[j]
        << ", " << arm.info().upper[j] << "])";
      return make_error(s.str());
    }
  return {};
}

Result<FieldLookup> load_lookup(const std::string& path, const baker::BakeJob& subject) {
  Result<formats::FieldFile> file = metadata::load_field_file(path);
  if (!file) return make_error(file.error());
  Result<fields::ArmModel> model = metadata::arm_from_file(*file);
  if (!model) return make_error(path + ": " + model.error());
  const fields::UpperLimb4* limb = fields::model_as<fields::UpperLimb4>(*model);
  if (!limb) return make_error(path + ": a field of another model; the assessment grades the upper_limb4 arm");
  Result<fields::ArmModel> own = baker::arm_model(subject, limb->side());
  if (!own) return make_error(own.error());
  if (Result<void> same = check_same_arm(*limb, *fields::model_as<fields::UpperLimb4>(*own), path); !same)
    return make_error(same.error());
  FieldLookup f;
  f.side = limb->side();
  f.task_space = file->kind == "tsef";
  if (f.task_space) {
    Result<fields::TsefDefinition> def = metadata::tsef_definition_from_file(*file);
    if (!def) return make_error(path + ": " + def.error());
    f.p0 = Eigen::Vector3d(def->p0[0], def->p0[1], def->p0[2]);
  }
  Result<runtime::AnyGrid> grid = formats::to_runtime_grid(*file);
  if (!grid) return make_error(path + ": " + grid.error());
  const int expected = f.task_space ? 3 : 4;
  if (grid->dim() != expected)
    return make_error(path + ": " + std::to_string(grid->dim()) + " axes, a " + file->kind +
                      " field of the upper limb has " + std::to_string(expected));
  f.grid = std::move(grid.value());
  f.file = std::move(file.value());
  return f;
}

Result<ArmAssessment> assess_arm(const motion::ArmTrack& track, const baker::BakeJob& subject,
                                 const FieldLookup* field) {
  Result<fields::ArmModel> model = baker::arm_model(subject, track.side);
  if (!model) return make_error(model.error());
  const fields::UpperLimb4& arm = *fields::model_as<fields::UpperLimb4>(*model);
  Result<motion::ModelTrack> joints = motion::model_joints(track, arm);
  if (!joints) return make_error(joints.error());
  const fields::RulaOptions options = subject.assessor ? subject.assessor->rula : fields::RulaOptions{};
  ArmAssessment a;
  a.side = track.side;
  a.source = track.source;
  a.track = std::move(joints.value());
  const std::size_t n = a.track.q.size();
  a.rula.reserve(n);
  a.surrogate.reserve(n);
  for (const Eigen::Vector4d& q : a.track.q) {
    Result<fields::RulaScore> s = fields::rula_score(arm, q, options);
    if (!s) return make_error(s.error());
    Result<fields::RulaSurrogate> g = fields::rula_surrogate(arm, q, options);
    if (!g) return make_error(g.error());
    a.rula.push_back(*s);
    a.surrogate.push_back(*g);
  }
  if (!field) return a;
  const int d = field->grid.dim();
  a.field_value.resize(n);
  a.field_gradient.assign(n, Eigen::VectorXd::Zero(d));
  a.improvement.assign(n, Eigen::VectorXd::Zero(d));
  a.field_status.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::VectorXd x(d);
    if (field->task_space)
      x = field->p0 + arm.fk(a.track.q[i]);
    else
      x = a.track.q[i];
    a.field_status[i] = field->grid.sample(x.data(), &a.field_value[i], a.field_gradient[i].data());
    const double norm = a.field_gradient[i].norm();
    if (norm > 0.0) a.improvement[i] = -a.field_gradient[i] / norm;
  }
  return a;
}

}  // namespace

int action_level(int score) noexcept { return score <= 2 ? 1 : score <= 4 ? 2 : score <= 6 ? 3 : 4; }

const char* action_level_text(int level) noexcept {
  switch (level) {
    case 1: return "acceptable";
    case 2: return "investigate further";
    case 3: return "investigate and change soon";
    default: return "investigate and change immediately";
  }
}

Result<Assessment> assess(const AssessmentRequest& request) {
  Result<motion::Recording> rec = motion::read_recording(request.recording, request.joints);
  if (!rec) return make_error(rec.error());
  baker::BakeJob subject;
  if (request.subject) {
    subject = *request.subject;
  } else {
    subject.model = std::string(fields::UpperLimb4::kName);
    subject.arms.clear();
    for (const motion::ArmTrack& t : rec->arms) subject.arms.push_back(t.side);
  }
  const fields::ModelEntry* entry = fields::find_model(subject.model);
  if (!entry || !entry->rula)
    return make_error((subject.path.empty() ? std::string("the subject") : subject.path) +
                      ": field.model is " + subject.model +
                      "; recorded motion is graded on the upper_limb4 arm");
  std::optional<FieldLookup> field;
  if (!request.field.empty()) {
    Result<FieldLookup> f = load_lookup(request.field, subject);
    if (!f) return make_error(f.error());
    field = std::move(f.value());
  }
  std::vector<fields::Side> arms = request.arms;
  if (arms.empty()) arms = field ? std::vector<fields::Side>{field->side} : subject.arms;
  Assessment out;
  out.recording = request.recording;
  out.format = rec->format;
  out.notes = rec->notes;
  out.time_s = rec->time_s;
  out.height_m = subject.subject.height;
  out.subject_config = subject.path;
  if (field) {
    out.field = request.field;
    out.field_kind = field->file.kind;
    for (const formats::AxisInfo& ax : field->file.axes) {
      out.field_axes.push_back(ax.name);
      out.field_units.push_back(ax.units);
    }
  }
  for (fields::Side side : {fields::Side::Right, fields::Side::Left}) {
    if (std::find(arms.begin(), arms.end(), side) == arms.end()) continue;
    const motion::ArmTrack* track = rec->arm(side);
    if (!track) {
      std::string has;
      for (const motion::ArmTrack& t : rec->arms) has += (has.empty() ? "" : ", ") + side_name(t.side);
      return make_error(request.recording + ": no " + side_name(side) + " arm (it has: " +
                        (has.empty() ? std::string("none") : has) + ")");
    }
    if (field && field->side != side)
      return make_error(request.field + ": a field of the " + side_name(field->side) +
                        " arm; it cannot grade the " + side_name(side) + " arm");
    Result<ArmAssessment> a = assess_arm(*track, subject, field ? &*field : nullptr);
    if (!a) return make_error(a.error());
    out.arms.push_back(std::move(a.value()));
  }
  if (out.arms.empty()) return make_error("no arm to assess");
  return out;
}

ArmSummary Assessment::summary(std::size_t index) const {
  const ArmAssessment& a = arms.at(index);
  ArmSummary s;
  s.side = a.side;
  s.frames = a.rula.size();
  const std::size_t n = s.frames;
  if (n == 0) return s;
  s.duration_s = time_s.back() - time_s.front();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double before = i > 0 ? time_s[i] - time_s[i - 1] : 0.0;
    const double after = i + 1 < n ? time_s[i + 1] - time_s[i] : 0.0;
    const int level = action_level(a.rula[i].score_c) - 1;
    ++s.level_frames[static_cast<std::size_t>(level)];
    s.level_seconds[static_cast<std::size_t>(level)] += 0.5 * (before + after);
    sum += a.surrogate[i].value;
    s.surrogate_max = std::max(s.surrogate_max, a.surrogate[i].value);
    s.outside_limits += a.track.within_limits[i] ? 0 : 1;
    s.axial_held += a.track.axial_held[i];
    if (!a.field_status.empty() && a.field_status[i] == runtime::Status::Ok) {
      s.field_mean += a.field_value[i];
      ++s.field_inside;
    }
  }
  s.surrogate_mean = sum / static_cast<double>(n);
  if (s.field_inside > 0) s.field_mean /= static_cast<double>(s.field_inside);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    if (a.rula[x].score_c != a.rula[y].score_c) return a.rula[x].score_c > a.rula[y].score_c;
    return a.surrogate[x].value > a.surrogate[y].value;
  });
  order.resize(std::min<std::size_t>(n, 5));
  s.worst = order;
  return s;
}

}  // namespace csef::study
