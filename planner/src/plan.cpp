#include "csef/planner/plan.hpp"

#include <algorithm>
#include <cmath>

namespace csef::planner {

const char* to_string(PlanStatus status) noexcept {
  switch (status) {
    case PlanStatus::Reached:
      return "reached";
    case PlanStatus::MaxIterations:
      return "max_iterations";
    case PlanStatus::Stuck:
      return "stuck";
    case PlanStatus::Unreachable:
      return "unreachable";
    case PlanStatus::InvalidInput:
      return "invalid_input";
    case PlanStatus::NoPath:
      return "no_path";
    case PlanStatus::BranchJump:
      return "branch_jump";
    case PlanStatus::Infeasible:
      return "infeasible";
  }
  return "unknown";
}

double min_jerk_phase(double tau) noexcept {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

namespace {

// Safeguarded Newton on phase(tau) = s inside the bracket [lo, hi], from `guess`: a Newton
// step that leaves the bracket (the derivative 30 tau^2 (1 - tau)^2 vanishes at both ends)
// is replaced by bisection. Converges in a handful of steps from a nearby guess, where
// plain bisection needs 50.
double invert_phase(double s, double guess) noexcept {
  if (!(s > 0.0)) return 0.0;  // also NaN
  if (s >= 1.0) return 1.0;
  double lo = 0.0;
  double hi = 1.0;
  double t = std::clamp(guess, 0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const double f = min_jerk_phase(t) - s;
    // 1e-13 in phase is < 1e-13 s on a path of up to 1000 s: far below any clock.
    if (std::abs(f) <= 1e-13) return t;
    (f < 0.0 ? lo : hi) = t;
    const double d = 30.0 * t * t * (1.0 - t) * (1.0 - t);
    double next = d > 0.0 ? t - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-15 || hi - lo <= 1e-15) return next;
    t = next;
  }
  return t;
}

}  // namespace

double min_jerk_phase_inverse(double s) noexcept { return invert_phase(s, s); }

std::vector<double> time_stamps(const std::vector<double>& s, const TimingOptions& options) {
  std::vector<double> time;
  if (!(options.max_joint_speed > 0.0) || !std::isfinite(options.max_joint_speed) ||
      !(options.min_duration >= 0.0) || !std::isfinite(options.min_duration)) {
    return time;
  }
  const std::size_t n = s.size();
  if (n == 0) return time;
  const double length = s.back() - s.front();
  if (!std::isfinite(length)) return time;
  for (std::size_t k = 1; k < n; ++k) {
    if (!(s[k] >= s[k - 1])) return time;  // decreasing or NaN
  }
  // Peak of d/dt [L phase(t/T)] is L * 15/8 / T (at tau = 1/2).
  const double duration = std::max(options.min_duration, 1.875 * length / options.max_joint_speed);
  time.resize(n, 0.0);
  if (length <= 0.0) {
    if (n > 1) time.back() = duration;
    return time;
  }
  double tau = 0.0;  // warm start: tau_k is close to tau_{k-1}
  for (std::size_t k = 0; k < n; ++k) {
    tau = invert_phase((s[k] - s.front()) / length, tau);
    time[k] = duration * tau;
  }
  time.front() = 0.0;
  time.back() = duration;
  return time;
}

bool time_parametrise(Plan& plan, const TimingOptions& options) {
  plan.time.clear();
  if (!(options.max_joint_speed > 0.0) || !std::isfinite(options.max_joint_speed) ||
      !(options.min_duration >= 0.0) || !std::isfinite(options.min_duration)) {
    return false;
  }
  const std::size_t n = plan.q.size();
  if (n == 0) return true;
  // Cumulative joint-space arc length (Euclidean, rad).
  std::vector<double> s(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + (plan.q[k] - plan.q[k - 1]).norm();
  plan.time = time_stamps(s, options);
  return plan.time.size() == n;
}

}  // namespace csef::planner
