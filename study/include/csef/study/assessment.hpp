// Assessment of recorded motion (docs/motion.md): a BVH or OpenSim recording (csef::motion)
// mapped to a subject's 4-DoF arms, and per frame the RULA score with every part, the
// differentiable surrogate with dS/dq, and with a baked field its value, gradient and the
// direction of improvement; a summary (time in each RULA action level, worst frames); the
// files (frames.csv, assessment.h5, summary.md, timeline.png). `csef assess` and
// `csef.assess` are two faces of this.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "csef/baker/bake_job.hpp"
#include "csef/fields/rula_score.hpp"
#include "csef/fields/rula_surrogate.hpp"
#include "csef/motion/bvh.hpp"
#include "csef/motion/model_joints.hpp"
#include "csef/runtime/result.hpp"
#include "csef/runtime/status.hpp"

namespace csef::study {

struct AssessmentRequest {
  std::string recording;  ///< a .bvh, .mot or .sto file
  motion::BvhJointNames joints;  ///< BVH joint names where the built-in names do not find them
  /// The subject (segments, arms, joint limits, [assessor] RULA inputs): a bake config, as
  /// `csef score --subject` reads it. Unset: the default subject (height 1.75 m, the paper's
  /// limits, RULA's defaults) with the arms the recording has.
  std::optional<baker::BakeJob> subject;
  std::string field;  ///< a baked field file (kind csef or tsef) of one arm of the subject, or ""
  /// The arms to assess ("right", "left"); empty: the field's arm with a field, else the
  /// subject's arms (those the recording has).
  std::vector<fields::Side> arms;
};

/// The RULA action level of a grand score: 1 (score 1-2, acceptable), 2 (3-4, investigate
/// further), 3 (5-6, investigate and change soon), 4 (7, change immediately).
int action_level(int score) noexcept;
/// The action level's words ("acceptable", ...), level 1..4.
const char* action_level_text(int level) noexcept;

/// One arm through the recording; every vector has one entry per frame.
struct ArmAssessment {
  fields::Side side = fields::Side::Right;
  std::string source;  ///< the recording's joints or coordinates it came from
  motion::ModelTrack track;  ///< q (rad), axial_held, within_limits
  std::vector<fields::RulaScore> rula;
  std::vector<fields::RulaSurrogate> surrogate;
  // With a field (empty without): the lookup at q (kind csef) or at the hand p0 + FK(q)
  // (kind tsef, m in the task frame), its gradient (per axis unit), the unit direction of
  // steepest descent -grad/|grad| (0 where the gradient is 0, inside Omega), and the status.
  std::vector<double> field_value;
  std::vector<Eigen::VectorXd> field_gradient;
  std::vector<Eigen::VectorXd> improvement;
  std::vector<runtime::Status> field_status;
};

/// What the summary says of one arm.
struct ArmSummary {
  fields::Side side = fields::Side::Right;
  std::size_t frames = 0;
  double duration_s = 0.0;
  /// Per action level 1..4 (index 0..3): frames and seconds (each frame weighs half the
  /// intervals to its neighbours, so the seconds add up to the recording's duration).
  std::array<std::size_t, 4> level_frames{};
  std::array<double, 4> level_seconds{};
  double surrogate_mean = 0.0, surrogate_max = 0.0;
  std::size_t outside_limits = 0, axial_held = 0;
  /// The worst frames (highest grand score, then surrogate), at most five, worst first.
  std::vector<std::size_t> worst;
  /// With a field: the mean value over the frames inside its grid, and their count.
  double field_mean = 0.0;
  std::size_t field_inside = 0;
};

struct Assessment {
  std::string recording, format;  ///< the file and "bvh", "mot" or "sto"
  std::vector<std::string> notes;  ///< what the reader assumed
  std::vector<double> time_s;
  std::vector<ArmAssessment> arms;
  double height_m = 0.0;  ///< the subject's
  std::string subject_config;  ///< its path, "" for the default subject
  std::string field, field_kind;  ///< the field file and its kind ("csef", "tsef"), or ""
  std::vector<std::string> field_axes, field_units;  ///< its axis names and units

  ArmSummary summary(std::size_t arm) const;
};

/// Reads the recording and assesses every frame. Errors are one line: the recording's (the
/// reader's), the subject's (not upper_limb4), the field's (unreadable, another model, baked for
/// other segments, limits or arm than the subject's), an arm the recording or the subject lacks.
Result<Assessment> assess(const AssessmentRequest& request);

/// The frames as CSV: a header line, then one row per frame and arm.
std::string assessment_csv(const Assessment& a);
/// The summary as Markdown.
std::string assessment_summary(const Assessment& a);
/// The assessment as an HDF5 file image (one group per arm, named dimensions, units; opens in
/// xarray with engine "h5netcdf" and group "right"). Errors: one line.
Result<std::string> assessment_hdf5(const Assessment& a);

/// Writes frames.csv, assessment.h5, summary.md and, when `figure`, timeline.png (drawn from
/// frames.csv by tools/assessment_figure.py) into the folder `out`, all or nothing. Errors:
/// one line.
Result<void> write_assessment(const Assessment& a, const std::string& out, bool figure);

}  // namespace csef::study
