// The assessment's files: frames.csv (one row per frame and arm), summary.md, assessment.h5
// (a group per arm, netCDF-4 dimensions) and timeline.png, written all or nothing.
#include <cmath>
#include <sstream>

#include <hdf5_hl.h>

#include "csef/fields/numbers.hpp"
#include "csef/study/assessment.hpp"
#include "csef/study/figure_script.hpp"
#include "csef/study/number_text.hpp"
#include "hdf5_image.hpp"
#include "output_folder.hpp"

namespace csef::study {
namespace {

// Every double at full precision: a row of the CSV reproduces the frame exactly.
std::string full(double x) { return sci(x, 17); }
std::string short_number(double x, int digits = 4) { return sci(x, digits); }

const char* const kStatusMeanings = "ok out_of_bounds invalid_input dimension_mismatch not_loaded";

}  // namespace

std::string assessment_csv(const Assessment& a) {
  std::ostringstream s;
  s << "time_s,frame,arm,q1,q2,q3,q4,within_limits,axial_held,elevation_deg,extension_deg,"
       "abduction_deg,elbow_flexion_deg,hand_lateral_m,upper_arm_position,abducted,upper_arm,"
       "lower_arm,across_midline,out_to_side,wrist,wrist_twist,score_a,wrist_arm,score_b,"
       "neck_trunk_leg,rula,action_level,surrogate,dS_dq1,dS_dq2,dS_dq3,dS_dq4";
  if (!a.field.empty()) {
    s << ",field_status,field_value";
    for (const std::string& ax : a.field_axes) s << ",d_" << ax;
    for (const std::string& ax : a.field_axes) s << ",improve_" << ax;
  }
  s << "\n";
  for (std::size_t i = 0; i < a.time_s.size(); ++i)
    for (const ArmAssessment& arm : a.arms) {
      const fields::RulaScore& r = arm.rula[i];
      const fields::RulaSurrogate& g = arm.surrogate[i];
      s << full(a.time_s[i]) << "," << i << "," << fields::to_string(arm.side);
      for (int j = 0; j < 4; ++j) s << "," << full(arm.track.q[i][j]);
      s << "," << int(arm.track.within_limits[i]) << "," << int(arm.track.axial_held[i]);
      const fields::RulaAngles& an = r.angles;
      for (double x : {an.elevation_deg, an.extension_deg, an.abduction_deg, an.elbow_flexion_deg,
                       an.hand_lateral_m})
        s << "," << full(x);
      s << "," << r.upper_arm_position << "," << int(r.abducted) << "," << r.upper_arm << ","
        << r.lower_arm << "," << int(r.across_midline) << "," << int(r.out_to_side) << ","
        << r.wrist << "," << r.wrist_twist << "," << r.score_a << "," << r.wrist_arm << ","
        << r.score_b << "," << r.neck_trunk_leg << "," << r.score_c << ","
        << action_level(r.score_c) << "," << full(g.value);
      for (int j = 0; j < 4; ++j) s << "," << full(g.gradient[j]);
      if (!a.field.empty()) {
        s << "," << runtime::to_string(arm.field_status[i]) << "," << full(arm.field_value[i]);
        for (Eigen::Index j = 0; j < arm.field_gradient[i].size(); ++j)
          s << "," << full(arm.field_gradient[i][j]);
        for (Eigen::Index j = 0; j < arm.improvement[i].size(); ++j)
          s << "," << full(arm.improvement[i][j]);
      }
      s << "\n";
    }
  return s.str();
}

std::string assessment_summary(const Assessment& a) {
  std::ostringstream s;
  const double deg = 180.0 / fields::kPi;
  s << "# Assessment of " << a.recording << "\n\n";
  s << "- recording: " << a.format << ", " << a.time_s.size() << " frames, "
    << short_number(a.time_s.back() - a.time_s.front()) << " s\n";
  s << "- subject: " << (a.subject_config.empty() ? "the default subject" : a.subject_config)
    << ", height " << short_number(a.height_m) << " m\n";
  if (!a.field.empty()) s << "- field: " << a.field << " (kind " << a.field_kind << ")\n";
  for (const std::string& n : a.notes) s << "- note: " << n << "\n";
  for (std::size_t k = 0; k < a.arms.size(); ++k) {
    const ArmAssessment& arm = a.arms[k];
    const ArmSummary m = a.summary(k);
    s << "\n## " << fields::to_string(arm.side) << " arm (" << arm.source << ")\n\n";
    s << "| RULA action level | grand score | frames | time (s) | share |\n| --- | --- | --- | --- | --- |\n";
    const char* scores[4] = {"1-2", "3-4", "5-6", "7"};
    for (std::size_t l = 0; l < 4; ++l) {
      const double share = m.duration_s > 0 ? m.level_seconds[l] / m.duration_s
                                            : double(m.level_frames[l]) / double(m.frames);
      s << "| " << l + 1 << " " << action_level_text(int(l) + 1) << " | " << scores[l] << " | "
        << m.level_frames[l] << " | " << short_number(m.level_seconds[l]) << " | "
        << short_number(100.0 * share, 3) << " % |\n";
    }
    s << "\nSurrogate S: mean " << short_number(m.surrogate_mean) << ", max "
      << short_number(m.surrogate_max) << ". Frames outside the joint limits: "
      << m.outside_limits << "; with the axial rotation held (elbow nearly straight): "
      << m.axial_held << ".\n";
    if (!a.field.empty())
      s << "Field (" << a.field_kind << "): mean " << short_number(m.field_mean) << " over the "
        << m.field_inside << " frames inside its grid (" << m.frames - m.field_inside
        << " outside).\n";
    s << "\nWorst frames:\n\n| frame | time (s) | RULA | S | q (deg) |\n| --- | --- | --- | --- | --- |\n";
    for (std::size_t i : m.worst) {
      const Eigen::Vector4d& q = arm.track.q[i];
      s << "| " << i << " | " << short_number(a.time_s[i]) << " | " << arm.rula[i].score_c << " | "
        << short_number(arm.surrogate[i].value) << " | " << short_number(q[0] * deg, 3) << ", "
        << short_number(q[1] * deg, 3) << ", " << short_number(q[2] * deg, 3) << ", "
        << short_number(q[3] * deg, 3) << " |\n";
    }
  }
  return s.str();
}

namespace {

bool set_string(hid_t loc, const char* name, const char* attr, const std::string& value) {
  return H5LTset_attribute_string(loc, name, attr, value.c_str()) >= 0;
}

// An int dataset over time with its description, and its flag meanings when it is a flag.
bool write_ints(hid_t g, const char* name, const std::vector<int>& v, const char* long_name,
                const char* flag_meanings = nullptr, int flags = 0) {
  bool ok = write_int_dataset(g, name, v.data(), v.size()) && set_string(g, name, "long_name", long_name) &&
            set_string(g, name, "units", "1") && attach_dimensions(g, name, {"time"});
  if (ok && flag_meanings) {
    std::vector<int> values(static_cast<std::size_t>(flags));
    for (int k = 0; k < flags; ++k) values[static_cast<std::size_t>(k)] = k;
    ok = H5LTset_attribute_int(g, name, "flag_values", values.data(), values.size()) >= 0 &&
         set_string(g, name, "flag_meanings", flag_meanings);
  }
  return ok;
}

bool write_doubles(hid_t g, const char* name, const std::vector<double>& v, std::size_t cols,
                   const char* units, const char* long_name, const char* second_dim = nullptr) {
  return write_double_dataset(g, name, v.data(), v.size() / cols, cols, units, long_name) &&
         (second_dim ? attach_dimensions(g, name, {"time", second_dim})
                     : attach_dimensions(g, name, {"time"}));
}

bool write_arm(hid_t file, const Assessment& a, const ArmAssessment& arm) {
  const hid_t g = create_group(file, std::string(fields::to_string(arm.side)).c_str());
  if (g < 0) return false;
  const std::size_t n = a.time_s.size();
  bool ok = write_double_dataset(g, "time", a.time_s.data(), n, 1, "s", "time from the recording's first frame") &&
            make_dimension_scale(g, "time") &&
            write_label_dimension(g, "joint", {"q1", "q2", "q3", "q4"}, "the 4-DoF arm's joints");
  std::vector<double> q(4 * n), dq(4 * n), surrogate(n);
  std::vector<double> angles[5];
  for (auto& v : angles) v.resize(n);
  std::vector<int> parts[14];
  for (auto& v : parts) v.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const fields::RulaScore& r = arm.rula[i];
    for (int j = 0; j < 4; ++j) {
      q[4 * i + static_cast<std::size_t>(j)] = arm.track.q[i][j];
      dq[4 * i + static_cast<std::size_t>(j)] = arm.surrogate[i].gradient[j];
    }
    surrogate[i] = arm.surrogate[i].value;
    const double an[5] = {r.angles.elevation_deg, r.angles.extension_deg, r.angles.abduction_deg,
                          r.angles.elbow_flexion_deg, r.angles.hand_lateral_m};
    for (int k = 0; k < 5; ++k) angles[k][i] = an[k];
    const int p[14] = {r.score_c, action_level(r.score_c) - 1, r.upper_arm_position, r.upper_arm,
                       r.lower_arm, r.wrist, r.wrist_twist, r.score_a, r.wrist_arm, r.score_b,
                       r.neck_trunk_leg, int(r.abducted), int(r.across_midline), int(r.out_to_side)};
    for (int k = 0; k < 14; ++k) parts[k][i] = p[k];
  }
  ok = ok && write_doubles(g, "q", q, 4, "rad", "joint angles of the 4-DoF arm", "joint") &&
       write_doubles(g, "surrogate", surrogate, 1, "1", "differentiable RULA surrogate S") &&
       write_doubles(g, "surrogate_gradient", dq, 4, "rad-1", "dS/dq", "joint");
  const char* angle_names[5] = {"elevation", "extension", "abduction", "elbow_flexion", "hand_lateral"};
  const char* angle_units[5] = {"degree", "degree", "degree", "degree", "m"};
  for (int k = 0; k < 5; ++k)
    ok = ok && write_doubles(g, angle_names[k], angles[k], 1, angle_units[k], (std::string("RULA input: ") + angle_names[k]).c_str());
  const char* part_names[14] = {"rula", "action_level", "upper_arm_position", "upper_arm", "lower_arm", "wrist",
                                "wrist_twist", "score_a", "wrist_arm", "score_b", "neck_trunk_leg",
                                "abducted", "across_midline", "out_to_side"};
  for (int k = 0; k < 14; ++k) {
    const bool flag = k >= 11;
    ok = ok && write_ints(g, part_names[k], parts[k], (std::string("RULA ") + part_names[k]).c_str(),
                          k == 1 ? "acceptable investigate change_soon change_now" : flag ? "no yes" : nullptr,
                          k == 1 ? 4 : 2);
  }
  std::vector<int> within(arm.track.within_limits.begin(), arm.track.within_limits.end());
  std::vector<int> held(arm.track.axial_held.begin(), arm.track.axial_held.end());
  ok = ok && write_ints(g, "within_limits", within, "q within the subject's joint limits", "no yes", 2) &&
       write_ints(g, "axial_held", held, "q3 held from a neighbouring frame (elbow nearly straight)", "no yes", 2);
  if (ok && !a.field.empty()) {
    const std::size_t d = a.field_axes.size();
    std::vector<std::string> labels;
    for (const std::string& ax : a.field_axes) labels.push_back(ax);
    std::vector<double> grad(d * n), improve(d * n);
    std::vector<int> status(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < d; ++j) {
        grad[d * i + j] = arm.field_gradient[i][static_cast<Eigen::Index>(j)];
        improve[d * i + j] = arm.improvement[i][static_cast<Eigen::Index>(j)];
      }
      status[i] = static_cast<int>(arm.field_status[i]);
    }
    const std::string units = a.field_kind == "tsef" ? "m" : "rad";
    ok = write_label_dimension(g, "field_axis", labels, "the field's axes") &&
         write_doubles(g, "field_value", arm.field_value, 1, "1", "baked ergonomic field value (weighted rad)") &&
         write_doubles(g, "field_gradient", grad, d, (units + "-1").c_str(), "gradient of the field along its axes", "field_axis") &&
         write_doubles(g, "improvement", improve, d, "1", "unit direction of steepest descent of the field", "field_axis") &&
         write_ints(g, "field_status", status, "status of the field lookup", kStatusMeanings, 5);
  }
  ok = set_string(g, ".", "source", arm.source) && ok;
  return H5Gclose(g) >= 0 && ok;
}

}  // namespace

Result<std::string> assessment_hdf5(const Assessment& a) {
  return build_hdf5_image(
      [&](hid_t f) {
        bool ok = set_string(f, ".", "Conventions", "CF-1.8") &&
                  set_string(f, ".", "title", "csef assessment of recorded motion") &&
                  set_string(f, ".", "recording", a.recording) && set_string(f, ".", "format", a.format) &&
                  set_string(f, ".", "subject_config", a.subject_config) &&
                  H5LTset_attribute_double(f, ".", "height_m", &a.height_m, 1) >= 0 &&
                  set_string(f, ".", "field", a.field) && set_string(f, ".", "field_kind", a.field_kind);
        std::string notes, arms;
        for (const std::string& n : a.notes) notes += (notes.empty() ? "" : "; ") + n;
        for (const ArmAssessment& arm : a.arms) arms += (arms.empty() ? "" : " ") + std::string(fields::to_string(arm.side));
        ok = ok && set_string(f, ".", "notes", notes) && set_string(f, ".", "arms", arms);
        for (const ArmAssessment& arm : a.arms) ok = ok && write_arm(f, a, arm);
        return ok;
      },
      "assessment.h5");
}

Result<void> write_assessment(const Assessment& a, const std::string& out, bool figure) {
  if (Result<void> d = check_output_folder(out); !d) return make_error(d.error());
  Result<std::string> h5 = assessment_hdf5(a);
  if (!h5) return make_error(h5.error());
  Result<std::unique_ptr<OutputFolder>> folder = OutputFolder::open(out);
  if (!folder) return make_error(folder.error());
  OutputFolder& o = **folder;
  for (const auto& [name, text] : {std::pair<const char*, std::string>{"frames.csv", assessment_csv(a)},
                                   {"summary.md", assessment_summary(a)},
                                   {"assessment.h5", std::move(h5.value())}})
    if (Result<void> w = o.write(name, text); !w) return make_error(w.error());
  if (figure) {
    if (Result<void> st = o.stage({"timeline.png"}); !st) return make_error(st.error());
    auto staged = [&](const char* name) { return o.files.staged_path(o.file(name)); };
    if (Result<void> f = run_figure_script("assessment_figure.py", {staged("frames.csv"), staged("timeline.png")}); !f)
      return make_error(o.files.in_target_terms(f.error()));
  }
  return o.commit();
}

}  // namespace csef::study
