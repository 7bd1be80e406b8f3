#include "csef/sim/trial_design.hpp"

#include <algorithm>
#include <sstream>

namespace csef::sim {

std::string_view to_string(Timing t) noexcept {
  switch (t) {
    case Timing::Duration:
      return "duration";
    case Timing::HandSpeed:
      return "hand_speed";
    case Timing::Planner:
      return "planner";
  }
  return "duration";
}

std::optional<Timing> timing_from_string(std::string_view s) noexcept {
  for (Timing t : {Timing::Duration, Timing::HandSpeed, Timing::Planner})
    if (s == to_string(t)) return t;
  return std::nullopt;
}

std::string timing_text(const TrialDesign& design) {
  std::ostringstream s;
  switch (design.timing) {
    case Timing::Duration:
      s << "every plan lasts " << design.motion_time << " s";
      break;
    case Timing::HandSpeed:
      s << "every plan's peak hand speed is " << design.peak_hand_speed << " m/s";
      break;
    case Timing::Planner:
      s << "each planner's own timing";
      break;
  }
  return s.str();
}

PlanTiming plan_timing(const std::vector<HandPath>& paths, const TrialDesign& design) {
  double own = 0.0, peak = 0.0;  // under the planners' own timing: s, m/s
  for (const HandPath& p : paths) {
    if (!p.time || p.time->empty()) continue;
    const std::vector<double>& time = *p.time;
    own = std::max(own, time.back());
    for (std::size_t k = 1; k < p.hand.size() && k < time.size(); ++k)
      if (const double dt = time[k] - time[k - 1]; dt > 0.0)
        peak = std::max(peak, (p.hand[k] - p.hand[k - 1]).norm() / dt);
  }
  if (design.timing == Timing::Planner) return {1.0, own};
  if (!(own > 0.0) || !(peak > 0.0))
    return {1.0, design.timing == Timing::Duration ? design.motion_time : own};
  const double scale =
      design.timing == Timing::Duration ? design.motion_time / own : peak / design.peak_hand_speed;
  return {scale, own * scale};
}

ScoreCourse::ScoreCourse(double start_score, double target_score) noexcept {
  if (target_score < start_score) threshold_ = 0.5 * (start_score + target_score);
}

void ScoreCourse::add(double t_plan, double dt, double score) noexcept {
  area_ += dt * score;
  if (std::isnan(half_time_) && score <= threshold_) half_time_ = t_plan;
}

}  // namespace csef::sim
