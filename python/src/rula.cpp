// csef.rula.score(q, subject=..., arm=...): the discrete RULA score of a posture with all its
// parts, and the differentiable surrogate with its gradient (fields::rula_score,
// fields::rula_surrogate), as `csef score` reports them.
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "bindings.hpp"
#include "convert.hpp"
#include "csef/config/bake_config.hpp"
#include "csef/fields/model_limits.hpp"
#include "csef/fields/rula_score.hpp"
#include "csef/fields/rula_surrogate.hpp"

namespace csef::python {
namespace {

py::dict angles_dict(const fields::RulaAngles& a) {
  py::dict d;
  d["elevation_deg"] = a.elevation_deg;
  d["extension_deg"] = a.extension_deg;
  d["abduction_deg"] = a.abduction_deg;
  d["elbow_flexion_deg"] = a.elbow_flexion_deg;
  d["hand_lateral_m"] = a.hand_lateral_m;
  return d;
}

py::dict score(const py::handle& q, const py::object& subject_arg,
               const std::optional<std::string>& arm) {
  const std::optional<std::string> subject =
      subject_arg.is_none() ? std::nullopt
                            : std::optional<std::string>(to_path(subject_arg, "subject"));
  const fields::ModelEntry* entry = fields::find_model(fields::UpperLimb4::kName);
  const std::vector<double> joints = to_vector(q, entry->dof, "q");
  baker::BakeJob job;
  job.model = std::string(fields::UpperLimb4::kName);
  job.arms = {fields::Side::Right};
  fields::RulaOptions options;
  if (subject) {
    job = take(config::load_bake_config(*subject));
    if (job.assessor) options = job.assessor->rula;
  }
  fields::Side side = job.arms.front();
  if (arm) {
    if (*arm != "right" && *arm != "left")
      throw py::value_error("arm '" + *arm + "': expected right or left");
    side = *arm == "right" ? fields::Side::Right : fields::Side::Left;
  }
  const fields::ArmModel built = take(baker::arm_model(job, side));
  // RULA scores the upper limb only.
  const fields::UpperLimb4* limb = fields::model_as<fields::UpperLimb4>(built);
  if (!limb)
    throw LibraryError(job.path + ": field.model is " + job.model + ", not " +
                       std::string(fields::UpperLimb4::kName));
  const fields::UpperLimb4& model = *limb;
  const fields::UpperLimb4::Joints qj(joints.data());
  const fields::RulaScore s = take(fields::rula_score(model, qj, options));
  const fields::RulaSurrogate g = take(fields::rula_surrogate(model, qj, options));

  py::dict d;
  d["angles"] = angles_dict(s.angles);
  d["upper_arm_position"] = s.upper_arm_position;
  d["abducted"] = s.abducted;
  d["across_midline"] = s.across_midline;
  d["out_to_side"] = s.out_to_side;
  d["upper_arm"] = s.upper_arm;
  d["lower_arm"] = s.lower_arm;
  d["wrist"] = s.wrist;
  d["wrist_twist"] = s.wrist_twist;
  d["score_a"] = s.score_a;
  d["wrist_arm"] = s.wrist_arm;
  d["score_b"] = s.score_b;
  d["neck_trunk_leg"] = s.neck_trunk_leg;
  d["score"] = s.score_c;
  py::dict sur;
  sur["value"] = g.value;
  sur["upper_arm"] = g.upper_arm;
  sur["lower_arm"] = g.lower_arm;
  sur["score_a"] = g.score_a;
  sur["gradient"] = to_array({g.gradient.data(), g.gradient.data() + 4}, {4});
  d["surrogate"] = sur;
  d["arm"] = std::string(fields::to_string(side));
  // RULA's tables grade any angle; a posture outside the subject's limits is flagged (the
  // tool refuses it without --allow-outside-limits).
  const Result<void> in = fields::check_within_limits(model.info(), qj, "q");
  d["within_limits"] = in.ok();
  d["limits_message"] = in.ok() ? py::object(py::none()) : py::object(py::str(in.error()));
  return d;
}

}  // namespace

void bind_rula(py::module_& m) {
  py::module_ r =
      m.def_submodule("rula", "RULA (McAtamney and Corlett 1993) of upper-limb postures");
  r.def("score", &score, py::arg("q"), py::kw_only(), py::arg("subject") = py::none(),
        py::arg("arm") = py::none(),
        "RULA of posture q = (q1, q2, q3, q4) (rad) of the upper_limb4 model, as `csef score`: "
        "subject= a bake config whose subject (segments, arm, limits) and [assessor] inputs "
        "to use (default: the default subject, right arm); arm= 'right' or 'left' (default: "
        "the subject's first arm). Returns a dict: the discrete parts (upper_arm, lower_arm, "
        "wrist, wrist_twist, score_a, wrist_arm, score_b, neck_trunk_leg, score = the grand "
        "score 1-7, the +1 flags), the angles used (deg, m) and surrogate = {value (1..7), "
        "upper_arm, lower_arm, score_a, gradient (4,) per rad}, within_limits (False: q is "
        "outside the subject's joint limits, graded anyway; `csef score` refuses it) and "
        "limits_message (the joint and its limits, or None). Raises ValueError for a bad q "
        "or arm, csef.Error for a bad config.");
}

}  // namespace csef::python
