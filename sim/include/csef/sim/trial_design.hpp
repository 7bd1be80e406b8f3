// What makes the trials of a study like for like (docs/simulation.md, "Like-for-like
// trials"): every method's plan timed by one rule, every trial scored over the same window
// (the motion and the hold at the target that follows it, the task phase), the score taken
// with the assessor inputs the field's Omega was built with, and the score's time course.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "csef/fields/rula_options.hpp"

namespace csef::sim {

/// How a trial's plan is timed. Duration (the default): every plan is stretched uniformly
/// to TrialDesign::motion_time, so both methods move for the same time; HandSpeed: every plan
/// so that its peak hand speed is TrialDesign::peak_hand_speed; Planner: each planner's own
/// timing law (CSEF: peak joint speed, csef.max_joint_speed; PTP: peak hand speed,
/// ptp.max_hand_speed), which gives the methods different durations.
enum class Timing { Duration, HandSpeed, Planner };

std::string_view to_string(Timing t) noexcept;
/// "duration", "hand_speed" or "planner"; nullopt otherwise.
std::optional<Timing> timing_from_string(std::string_view s) noexcept;

struct TrialDesign {
  Timing timing = Timing::Duration;
  double motion_time = 2.0;       ///< s (Duration)
  double peak_hand_speed = 0.25;  ///< m/s (HandSpeed)
  /// The RULA inputs the model has no joint for (force, muscle use, wrist, ...): those of the
  /// subject's baked field (its [assessor] section), so that the reported score and Omega
  /// measure the same thing.
  fields::RulaOptions rula;
};

/// The design's timing rule in words, e.g. "every plan lasts 2 s" (for the summaries).
std::string timing_text(const TrialDesign& design);

/// One hand's planned path: time stamps (s, from 0, non-decreasing) and hand positions (m),
/// one per time stamp.
struct HandPath {
  const std::vector<double>* time = nullptr;
  std::vector<Eigen::Vector3d> hand;
};

struct PlanTiming {
  double scale = 1.0;     ///< every time stamp of the plans is multiplied by this
  double duration = 0.0;  ///< s: the longest plan's duration after scaling
};

/// The design's timing of a trial's plans (one per hand; co-carrying's two share one factor,
/// so they stay in step). Duration: the longest plan lasts motion_time; HandSpeed: the
/// fastest hand's peak speed between consecutive points is peak_hand_speed; Planner: scale 1.
/// Plans that do not move their hands keep scale 1 and last motion_time under Duration.
/// Uniform scaling keeps the path and the shape of its speed profile (a minimum-jerk
/// profile stays one); only the duration changes.
PlanTiming plan_timing(const std::vector<HandPath>& paths, const TrialDesign& design);

/// The score's time course over a trial's scored window, fed once per tick: its area
/// (score x s) and the time after the onset at which it first comes halfway from the start
/// posture's score to the target posture's (s; NaN until it does, or when the target
/// does not score lower than the start).
class ScoreCourse {
 public:
  ScoreCourse(double start_score, double target_score) noexcept;
  /// One tick of length dt (s) at t_plan (s after the onset) with the score `score`.
  void add(double t_plan, double dt, double score) noexcept;
  double area() const noexcept { return area_; }
  double half_time() const noexcept { return half_time_; }
  double threshold() const noexcept { return threshold_; }

 private:
  double threshold_ = NAN;
  double area_ = 0.0;
  double half_time_ = NAN;
};

}  // namespace csef::sim
