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

// Safeguarded Halley iteration on phase(tau) = s inside the bracket [lo, hi], from `guess`:
// phase' = 30 tau^2 (1 - tau)^2 and phase'' = 60 tau (1 - tau)(1 - 2 tau) are cheap, and the
// cubic convergence needs two evaluations from a guess within ~1e-3, where Newton needs four.
// A step that leaves the bracket (phase' vanishes at both ends) is replaced by bisection.
double invert_phase(double s, double guess) noexcept {
  if (!(s > 0.0)) return 0.0;  // also NaN
  if (s >= 1.0) return 1.0;
  double lo = 0.0;
  double hi = 1.0;
  double t = std::clamp(guess, 0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const double f = t * t * t * (10.0 + t * (-15.0 + 6.0 * t)) - s;
    // 1e-13 in phase is < 1e-13 s on a path of up to 1000 s: far below any clock.
    if (std::abs(f) <= 1e-13) return t;
    (f < 0.0 ? lo : hi) = t;
    const double u = 1.0 - t;
    const double d1 = 30.0 * t * t * u * u;
    const double d2 = 60.0 * t * u * (1.0 - 2.0 * t);
    const double den = 2.0 * d1 * d1 - f * d2;
    double next = den > 0.0 ? t - 2.0 * f * d1 / den : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-15 || hi - lo <= 1e-15) return next;
    t = next;
  }
  return t;
}

// Arc lengths s_k (rad, non-decreasing, finite) to time stamps t_k (s) in place.
void arc_length_to_time(std::vector<double>& s, const TimingOptions& options) noexcept {
  const std::size_t n = s.size();
  if (n == 0) return;
  const double s0 = s.front();
  const double length = s.back() - s0;
  // Peak of d/dt [L phase(t/T)] is L * 15/8 / T (at tau = 1/2).
  const double duration = std::max(options.min_duration, 1.875 * length / options.max_joint_speed);
  if (!(length > 0.0)) {
    std::fill(s.begin(), s.end(), 0.0);
    if (n > 1) s.back() = duration;
    return;
  }
  // Warm start: tau_k is close to tau_{k-1}; extrapolating the last two (the arc length grows
  // by similar steps) puts the guess within O(ds^2) of the root.
  double tau = 0.0, tau_prev = 0.0, ds_prev = 0.0, s_prev = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double sk = (s[k] - s0) / length;
    const double ds = sk - s_prev;
    const double guess = ds_prev > 0.0 ? tau + (tau - tau_prev) * (ds / ds_prev) : tau;
    tau_prev = tau;
    tau = invert_phase(sk, guess);
    ds_prev = ds;
    s_prev = sk;
    s[k] = duration * tau;
  }
  s.front() = 0.0;
  s.back() = duration;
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
  time = s;
  arc_length_to_time(time, options);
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
  // Cumulative joint-space arc length (Euclidean, rad), converted in place.
  plan.time.assign(n, 0.0);
  for (std::size_t k = 1; k < n; ++k)
    plan.time[k] = plan.time[k - 1] + (plan.q[k] - plan.q[k - 1]).norm();
  if (!std::isfinite(plan.time.back())) {
    plan.time.clear();
    return false;
  }
  arc_length_to_time(plan.time, options);
  return true;
}

}  // namespace csef::planner
