// csef.assess(recording, subject=..., field=..., arm=..., joints=...) -> csef.Assessment:
// recorded motion graded frame by frame, study::assess (csef/study/assessment.hpp) as
// `csef assess` calls it, with the frames as NumPy arrays and the tool's summary, CSV and
// output folder.
#include <pybind11/stl.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "csef/config/bake_config.hpp"
#include "csef/formats/input_file.hpp"
#include "csef/motion/bvh.hpp"
#include "csef/study/assessment.hpp"

namespace csef::python {
namespace {

using Shared = std::shared_ptr<study::Assessment>;

// One arm of an assessment; its arrays are built (copied) on each access, as Field's layers.
struct ArmResult {
  Shared a;
  std::size_t index = 0;
  const study::ArmAssessment& arm() const { return a->arms[index]; }
  std::size_t frames() const { return arm().track.q.size(); }
};

// A per-frame array of `T`: entry i is get(arm, i).
template <class T, class Get>
py::array_t<T> per_frame(const ArmResult& r, Get get) {
  const std::size_t n = r.frames();
  py::array_t<T> out(static_cast<py::ssize_t>(n));
  T* p = out.mutable_data();
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<T>(get(r.arm(), i));
  return out;
}

// The per-frame RULA score's member `M` as an array of `T`.
template <class T, class M>
py::array_t<T> rula_part(const ArmResult& r, M fields::RulaScore::*member) {
  return per_frame<T>(r, [member](const study::ArmAssessment& a, std::size_t i) { return a.rula[i].*member; });
}
template <class M>
py::array_t<double> rula_angle(const ArmResult& r, M fields::RulaAngles::*member) {
  return per_frame<double>(
      r, [member](const study::ArmAssessment& a, std::size_t i) { return a.rula[i].angles.*member; });
}

// (n, cols) float64 whose row i is row(arm, i) (any Eigen vector of `cols` entries).
template <class Row>
py::array_t<double> rows(const ArmResult& r, std::size_t cols, Row row) {
  const std::size_t n = r.frames();
  std::vector<double> data;
  data.reserve(n * cols);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& v = row(r.arm(), i);
    data.insert(data.end(), v.data(), v.data() + cols);
  }
  return to_array(data, {static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(cols)});
}

bool has_field(const ArmResult& r) { return !r.a->field.empty(); }

// A str, or None for "" (no subject config, no field).
py::object text_or_none(const std::string& s) { return s.empty() ? py::object(py::none()) : py::object(to_text(s)); }

py::list text_list(const std::vector<std::string>& v) {
  py::list l;
  for (const std::string& s : v) l.append(to_text(s));
  return l;
}

py::dict summary(const ArmResult& r) {
  const study::ArmSummary s = r.a->summary(r.index);
  py::dict d;
  d["arm"] = std::string(fields::to_string(s.side));
  d["frames"] = s.frames;
  d["duration_s"] = s.duration_s;
  py::array_t<std::int64_t> level_frames(4);
  for (std::size_t l = 0; l < 4; ++l) level_frames.mutable_data()[l] = static_cast<std::int64_t>(s.level_frames[l]);
  d["level_frames"] = level_frames;
  d["level_seconds"] = to_array({s.level_seconds.begin(), s.level_seconds.end()}, {4});
  d["surrogate_mean"] = s.surrogate_mean;
  d["surrogate_max"] = s.surrogate_max;
  d["outside_limits"] = s.outside_limits;
  d["axial_held"] = s.axial_held;
  d["worst"] = py::cast(s.worst);
  d["field_mean"] = has_field(r) ? py::object(py::float_(s.field_mean)) : py::object(py::none());
  d["field_inside"] = has_field(r) ? py::object(py::int_(s.field_inside)) : py::object(py::none());
  return d;
}

// The joints dict {key: BVH joint name} as motion::set_joint_name reads "key=NAME".
motion::BvhJointNames joint_names(const py::object& joints) {
  motion::BvhJointNames names;
  if (joints.is_none()) return names;
  if (!py::isinstance<py::dict>(joints))
    throw py::type_error("joints: expected a dict {key: BVH joint name} or None, not " +
                         std::string(py::str(joints.get_type().attr("__name__"))));
  for (const auto& [key, name] : joints.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key) || !py::isinstance<py::str>(name))
      throw py::type_error("joints: expected str keys and names, not " +
                           std::string(py::str(key.get_type().attr("__name__"))) + ": " +
                           std::string(py::str(name.get_type().attr("__name__"))));
    const std::string assignment = key.cast<std::string>() + "=" + name.cast<std::string>();
    if (Result<void> set = motion::set_joint_name(names, assignment); !set)
      throw py::value_error("joints " + set.error());
  }
  return names;
}

Shared assess_recording(const py::object& recording, const py::object& subject_arg, const py::object& field_arg,
              const std::optional<std::string>& arm, const py::object& joints) {
  // Every argument checked before anything is read: a bad argument is named first.
  study::AssessmentRequest request;
  request.recording = to_path(recording, "recording");
  const std::optional<std::string> subject =
      subject_arg.is_none() ? std::nullopt : std::optional<std::string>(to_path(subject_arg, "subject"));
  if (!field_arg.is_none()) request.field = to_path(field_arg, "field");
  if (arm) {
    if (*arm == "both")
      request.arms = {fields::Side::Right, fields::Side::Left};
    else if (std::optional<fields::Side> side = fields::side_from_string(*arm))
      request.arms = {*side};
    else
      throw py::value_error("arm '" + *arm + "': expected right, left or both");
  }
  request.joints = joint_names(joints);
  Result<study::Assessment> a = make_error("not run");
  {
    py::gil_scoped_release unlocked;
    if (subject) request.subject = take(config::load_bake_config(*subject));
    a = study::assess(request);
  }
  return std::make_shared<study::Assessment>(take(std::move(a)));
}

std::string arm_names(const study::Assessment& a) {
  std::string s;
  for (const study::ArmAssessment& arm : a.arms) s += (s.empty() ? "" : ", ") + std::string(fields::to_string(arm.side));
  return s;
}

std::string assessment_repr(const study::Assessment& a) {
  std::ostringstream s;
  const std::size_t n = a.time_s.size();
  s << "<csef.Assessment " << a.recording << " (" << a.format << "): " << n << " frames, "
    << (n ? a.time_s.back() - a.time_s.front() : 0.0) << " s, arms " << arm_names(a);
  if (!a.field.empty()) s << ", field " << a.field << " (" << a.field_kind << ")";
  return s.str() + ">";
}

std::string arm_repr(const ArmResult& r) {
  std::ostringstream s;
  const std::size_t n = r.frames();
  int lo = 7, hi = 1;
  for (const fields::RulaScore& x : r.arm().rula) lo = std::min(lo, x.score_c), hi = std::max(hi, x.score_c);
  s << "<csef.ArmResult " << fields::to_string(r.arm().side) << " (" << r.arm().source << "): " << n
    << " frames";
  if (n) s << ", RULA " << lo << ".." << hi;
  return s.str() + ">";
}

}  // namespace

void bind_assess(py::module_& m) {
  using R = const ArmResult&;
  using A = const study::ArmAssessment&;
  using I = std::size_t;
  py::class_<ArmResult>(m, "ArmResult",
                        "One arm of a csef.Assessment, every array one entry (row) per frame.")
      .def_property_readonly("arm", [](R r) { return std::string(fields::to_string(r.arm().side)); },
                             "'right' or 'left'")
      .def_property_readonly("source", [](R r) { return to_text(r.arm().source); },
                             "the recording's joints or coordinates the arm came from")
      .def_property_readonly("q", [](R r) { return rows(r, 4, [](A a, I i) -> const Eigen::Vector4d& { return a.track.q[i]; }); },
                             "(n, 4) float64, the model's joint angles (rad)")
      .def_property_readonly("within_limits", [](R r) { return per_frame<bool>(r, [](A a, I i) { return a.track.within_limits[i] != 0; }); },
                             "(n,) bool: q within the subject's joint limits")
      .def_property_readonly("axial_held", [](R r) { return per_frame<bool>(r, [](A a, I i) { return a.track.axial_held[i] != 0; }); },
                             "(n,) bool: q3 held from the nearest frame that fixed the axial rotation")
      .def_property_readonly("rula", [](R r) { return rula_part<int>(r, &fields::RulaScore::score_c); },
                             "(n,) int, the RULA grand score 1..7")
      .def_property_readonly("action_level", [](R r) { return per_frame<int>(r, [](A a, I i) { return study::action_level(a.rula[i].score_c); }); },
                             "(n,) int, the RULA action level 1..4")
      .def_property_readonly("upper_arm", [](R r) { return rula_part<int>(r, &fields::RulaScore::upper_arm); }, "(n,) int, 1..6")
      .def_property_readonly("upper_arm_position", [](R r) { return rula_part<int>(r, &fields::RulaScore::upper_arm_position); },
                             "(n,) int, before the adjustments")
      .def_property_readonly("lower_arm", [](R r) { return rula_part<int>(r, &fields::RulaScore::lower_arm); }, "(n,) int, 1..3")
      .def_property_readonly("wrist", [](R r) { return rula_part<int>(r, &fields::RulaScore::wrist); }, "(n,) int (given)")
      .def_property_readonly("wrist_twist", [](R r) { return rula_part<int>(r, &fields::RulaScore::wrist_twist); }, "(n,) int (given)")
      .def_property_readonly("score_a", [](R r) { return rula_part<int>(r, &fields::RulaScore::score_a); }, "(n,) int, table A")
      .def_property_readonly("score_b", [](R r) { return rula_part<int>(r, &fields::RulaScore::score_b); }, "(n,) int, table B")
      .def_property_readonly("wrist_arm", [](R r) { return rula_part<int>(r, &fields::RulaScore::wrist_arm); }, "(n,) int")
      .def_property_readonly("neck_trunk_leg", [](R r) { return rula_part<int>(r, &fields::RulaScore::neck_trunk_leg); }, "(n,) int")
      .def_property_readonly("abducted", [](R r) { return rula_part<bool>(r, &fields::RulaScore::abducted); }, "(n,) bool")
      .def_property_readonly("across_midline", [](R r) { return rula_part<bool>(r, &fields::RulaScore::across_midline); }, "(n,) bool")
      .def_property_readonly("out_to_side", [](R r) { return rula_part<bool>(r, &fields::RulaScore::out_to_side); }, "(n,) bool")
      .def_property_readonly("elevation_deg", [](R r) { return rula_angle(r, &fields::RulaAngles::elevation_deg); }, "(n,) float64, deg")
      .def_property_readonly("extension_deg", [](R r) { return rula_angle(r, &fields::RulaAngles::extension_deg); }, "(n,) float64, deg")
      .def_property_readonly("abduction_deg", [](R r) { return rula_angle(r, &fields::RulaAngles::abduction_deg); }, "(n,) float64, deg")
      .def_property_readonly("elbow_flexion_deg", [](R r) { return rula_angle(r, &fields::RulaAngles::elbow_flexion_deg); }, "(n,) float64, deg")
      .def_property_readonly("hand_lateral_m", [](R r) { return rula_angle(r, &fields::RulaAngles::hand_lateral_m); }, "(n,) float64, m")
      .def_property_readonly("surrogate", [](R r) { return per_frame<double>(r, [](A a, I i) { return a.surrogate[i].value; }); },
                             "(n,) float64, the differentiable RULA surrogate S in [1, 7]")
      .def_property_readonly("surrogate_gradient", [](R r) { return rows(r, 4, [](A a, I i) -> const Eigen::Vector4d& { return a.surrogate[i].gradient; }); },
                             "(n, 4) float64, dS/dq (per rad)")
      .def_property_readonly("field_value", [](R r) -> py::object {
            if (!has_field(r)) return py::none();
            return per_frame<double>(r, [](A a, I i) { return a.field_value[i]; });
          }, "(n,) float64, the field's value at the frame (None without a field)")
      .def_property_readonly("field_gradient", [](R r) -> py::object {
            if (!has_field(r)) return py::none();
            return rows(r, r.a->field_axes.size(), [](A a, I i) -> const Eigen::VectorXd& { return a.field_gradient[i]; });
          }, "(n, D) float64, the field's gradient (per axis unit; None without a field)")
      .def_property_readonly("improvement", [](R r) -> py::object {
            if (!has_field(r)) return py::none();
            return rows(r, r.a->field_axes.size(), [](A a, I i) -> const Eigen::VectorXd& { return a.improvement[i]; });
          }, "(n, D) float64, -grad/|grad| (0 where the gradient is 0; None without a field)")
      .def_property_readonly("field_status", [](R r) -> py::object {
            if (!has_field(r)) return py::none();
            py::list names;
            for (runtime::Status st : r.arm().field_status) names.append(runtime::to_string(st));
            return py::module_::import("numpy").attr("array")(names, "str");
          }, "(n,) str, each lookup's status name ('ok', 'out_of_bounds', ...; None without a field)")
      .def_property_readonly("summary", &summary,
                             "dict: frames, duration_s, level_frames (4,), level_seconds (4,) per action "
                             "level 1..4, surrogate_mean, surrogate_max, outside_limits, axial_held, "
                             "worst (frame indices, worst first), field_mean, field_inside (None without "
                             "a field)")
      .def("__repr__", &arm_repr);

  using S = const study::Assessment&;
  py::class_<study::Assessment, std::shared_ptr<study::Assessment>>(
      m, "Assessment", "Recorded motion graded frame by frame (csef.assess).")
      .def_property_readonly("recording", [](S a) { return to_text(a.recording); })
      .def_property_readonly("format", [](S a) { return a.format; }, "'bvh', 'mot' or 'sto'")
      .def_property_readonly("notes", [](S a) { return text_list(a.notes); }, "what the reader assumed")
      .def_property_readonly("time", [](S a) { return to_array(a.time_s, {static_cast<py::ssize_t>(a.time_s.size())}); },
                             "(n,) float64, each frame's time (s)")
      .def_property_readonly("height_m", [](S a) { return a.height_m; }, "the subject's height (m)")
      .def_property_readonly("subject", [](S a) { return text_or_none(a.subject_config); },
                             "the subject's bake config, None for the default subject")
      .def_property_readonly("field", [](S a) { return text_or_none(a.field); }, "the field file, or None")
      .def_property_readonly("field_kind", [](S a) { return text_or_none(a.field_kind); }, "'csef', 'tsef' or None")
      .def_property_readonly("field_axes", [](S a) { return text_list(a.field_axes); }, "the field's axis names")
      .def_property_readonly("field_units", [](S a) { return text_list(a.field_units); }, "the field's axis units")
      .def_property_readonly("arms", [](const std::shared_ptr<study::Assessment>& a) {
            py::dict d;
            for (std::size_t k = 0; k < a->arms.size(); ++k)
              d[py::str(fields::to_string(a->arms[k].side))] = ArmResult{a, k};
            return d;
          }, "dict {'right': ArmResult, 'left': ArmResult} of the arms assessed, right first")
      .def("summary_markdown", [](S a) { return to_text(study::assessment_summary(a)); },
           "The summary as Markdown (summary.md)")
      .def("csv", [](S a) { return to_text(study::assessment_csv(a)); },
           "The frames as CSV (frames.csv): a header, then one row per frame and arm")
      .def("write", [](const std::shared_ptr<study::Assessment>& a, const py::object& out_arg, bool figures) {
            const std::string out = to_path(out_arg, "out");
            check(formats::check_output_name("out", out, formats::OutputName::Folder));
            Result<void> w = make_error("not run");
            {
              py::gil_scoped_release unlocked;
              w = study::write_assessment(*a, out, figures);
            }
            check(w);
          }, py::arg("out"), py::arg("figures") = true,
           "Writes frames.csv, assessment.h5, summary.md and, when figures, timeline.png into "
           "the folder out (all or nothing), as `csef assess --out` does. Raises csef.Error "
           "with the tool's one-line message.")
      .def("__repr__", &assessment_repr);

  m.def("assess", &assess_recording, py::arg("recording"), py::arg("subject") = py::none(),
        py::arg("field") = py::none(), py::arg("arm") = py::none(), py::arg("joints") = py::none(),
        "Grades recorded motion frame by frame, as `csef assess`: recording= a .bvh, .mot or "
        ".sto file; subject= a bake config whose subject (segments, arms, limits) and "
        "[assessor] inputs to use (default: the default 1.75 m subject with the recording's "
        "arms); field= a baked field (.h5) of one of the subject's arms, looked up at every "
        "frame; arm= 'right', 'left' or 'both' (default: the field's arm, else the subject's); "
        "joints= a dict of BVH joint names where the built-in names do not find them, "
        "{'right_upper_arm': 'RightArm', ...} (keys right_/left_ upper_arm, forearm, hand). "
        "Returns a csef.Assessment. The GIL is released while it runs. Raises csef.Error with "
        "the tool's one-line message (an unreadable recording, subject or field, an arm it "
        "lacks), ValueError for a bad arm or joints key.");
}

}  // namespace csef::python
