#include "csef/planner/case1.hpp"

#include <cmath>
#include <sstream>

#include "plan_builder.hpp"

namespace csef::planner {
namespace detail {

std::string format_vector(const fields::JointVector& v) {
  std::ostringstream s;
  s << '(';
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << ')';
  return s.str();
}

}  // namespace detail

namespace {

// A step that lowers f_e by less than this (weighted rad) is no progress; kCase1StallSteps of
// those in a row mean the flow has stalled (a joint limit, a ridge, a flat cell).
constexpr double kCase1Progress = 1e-12;
constexpr int kCase1StallSteps = 50;

}  // namespace

template <fields::KinematicModel M>
Plan plan_case1(const runtime::Grid<M::kDof>& field, const M& arm, const fields::TaskVector& p0_in,
                const fields::JointVector& q0_in, const Case1Options& o) {
  constexpr int D = M::kDof;
  typename M::Task p0;
  const bool p0_ok = detail::read_p0<M::kTaskDim>(p0_in, p0);
  detail::PlanBuilder<M> b("csef_case1", arm, p0_ok ? p0 : M::Task::Zero());
  if (!p0_ok)
    return b.finish(PlanStatus::InvalidInput, 0, "case 1: p0 must have task_dim finite entries");
  if (const Result<void> e = detail::check_field(field); !e) {
    return b.finish(PlanStatus::InvalidInput, 0, "case 1: " + e.error());
  }
  if (q0_in.size() != D || !q0_in.allFinite()) {
    return b.finish(PlanStatus::InvalidInput, 0,
                    "case 1: start posture q0 " + detail::format_vector(q0_in) + " must have " +
                        std::to_string(D) + " finite entries (rad)");
  }
  typename M::Joints w = M::Joints::Ones();
  if (o.weights.size() != 0) {
    if (o.weights.size() != D || !o.weights.allFinite() || (o.weights.array() <= 0.0).any()) {
      return b.finish(PlanStatus::InvalidInput, 0,
                      "case 1: weights " + detail::format_vector(o.weights) + " must be " +
                          std::to_string(D) + " positive numbers");
    }
    w = o.weights;
  }
  if (!(o.step > 0.0) || !std::isfinite(o.step) || !(o.tolerance >= 0.0) ||
      !std::isfinite(o.tolerance) || o.max_iterations < 1) {
    return b.finish(PlanStatus::InvalidInput, 0,
                    "case 1: step " + std::to_string(o.step) + " must be > 0, tolerance " +
                        std::to_string(o.tolerance) + " >= 0, max_iterations " +
                        std::to_string(o.max_iterations) + " >= 1");
  }
  if (!detail::valid_timing(o.timing)) {
    return b.finish(PlanStatus::InvalidInput, 0,
                    "case 1: timing needs max_joint_speed > 0 (rad/s) and min_duration >= 0 (s)");
  }
  b.set_timing(o.timing);
  const typename M::Joints lo = lower_limits(arm);
  const typename M::Joints hi = upper_limits(arm);
  typename M::Joints q = q0_in;
  if (const Result<void> e = detail::check_limits(arm, q, "start posture q0"); !e) {
    return b.finish(PlanStatus::InvalidInput, 0, "case 1: " + e.error());
  }
  const typename M::Joints w_inv = w.cwiseInverse();

  runtime::Sample<D> s = field.sample(q);
  // The flow moves a per step in the W metric: f_e(q0) / a steps plus the landing.
  if (std::isfinite(s.value) && s.value > 0.0) {
    b.reserve(static_cast<std::size_t>(std::min<double>(o.max_iterations, s.value / o.step) + 4.0));
  }
  b.add(q, s.value);
  double best = s.value;
  int stalled = 0;
  for (int it = 0; it < o.max_iterations; ++it) {
    if (s.value <= o.tolerance) return b.finish(PlanStatus::Reached, it);
    // W^-1 grad f_e is the gradient in u = W q, of unit norm for the exact CSEF; normalise
    // it anyway (the interpolated gradient is only close to unit) so |W dq| = a exactly.
    const typename M::Joints g_u = w_inv.cwiseProduct(s.gradient);
    const double g_norm = g_u.norm();
    if (!(g_norm > 1e-12)) {
      return b.finish(PlanStatus::Stuck, it,
                      "case 1: zero CSEF gradient at f_e = " + std::to_string(s.value));
    }
    // Never step further than the remaining distance f_e (in the W metric), so the flow
    // lands on the boundary of Omega instead of overshooting into it by up to a.
    const double a = std::min(o.step, s.value);
    q = (q - a * w_inv.cwiseProduct(g_u / g_norm)).cwiseMax(lo).cwiseMin(hi);
    s = field.sample(q);
    b.add(q, s.value);
    if (s.value < best - kCase1Progress) {
      best = s.value;
      stalled = 0;
    } else if (++stalled >= kCase1StallSteps) {
      return b.finish(PlanStatus::Stuck, it + 1,
                      "case 1: f_e stalled at " + std::to_string(s.value) +
                          " (a joint limit or a ridge of the field)");
    }
  }
  if (s.value <= o.tolerance) return b.finish(PlanStatus::Reached, o.max_iterations);
  return b.finish(PlanStatus::MaxIterations, o.max_iterations,
                  "case 1: " + std::to_string(o.max_iterations) +
                      " steps without f_e <= " + std::to_string(o.tolerance));
}

// The library's instantiations: one per registered model.
#define CSEF_PLANNER_INSTANTIATE_CASE1(M)                                                    \
  template Plan plan_case1<M>(const runtime::Grid<M::kDof>&, const M&, const fields::TaskVector&, \
                              const fields::JointVector&, const Case1Options&);
CSEF_FIELDS_REGISTERED_MODELS(CSEF_PLANNER_INSTANTIATE_CASE1)
#undef CSEF_PLANNER_INSTANTIATE_CASE1

}  // namespace csef::planner
