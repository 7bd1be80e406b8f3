// Internal: shared pieces of the single-arm planners -- input checks, waypoint recording
// (q, hand = p0 + FK(q), f_e from the baked field) and the wall clock.
#pragma once

#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#include "csef/fields/kinematic_model.hpp"
#include "csef/fields/model_limits.hpp"
#include "csef/planner/arm.hpp"
#include "csef/planner/plan.hpp"
#include "csef/runtime/grid.hpp"
#include "csef/runtime/result.hpp"

namespace csef::planner::detail {

template <fields::KinematicModel M>
class PlanBuilder {
 public:
  PlanBuilder(const char* name, const M& arm, const typename M::Task& p0)
      : arm_(arm), p0_(p0), start_(std::chrono::steady_clock::now()) {
    plan_.planner = name;
  }

  void add(const typename M::Joints& q, double f_e) {
    plan_.q.push_back(to_joint_vector(q));
    plan_.hand.push_back(to_task_vector<M::kTaskDim>(p0_ + arm_.fk(q)));
    plan_.f_e.push_back(f_e);
  }

  /// As add(), with the waypoint's own time stamp t (s), for a planner that times its path
  /// itself (PTP: the hand's minimum-jerk clock); finish() then keeps these stamps.
  void add(const typename M::Joints& q, double f_e, double t) {
    add(q, f_e);
    plan_.time.push_back(t);
  }

  /// The time parametrisation applied by finish() (checked by the caller first). Without
  /// it finish() leaves plan().time as add() made it.
  void set_timing(const TimingOptions& timing) {
    timing_ = timing;
    retime_ = true;
  }

  Plan finish(PlanStatus status, int iterations, std::string message = {}) {
    if (retime_) (void)time_parametrise(plan_, timing_);
    plan_.status = status;
    plan_.iterations = iterations;
    plan_.message = std::move(message);
    plan_.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return std::move(plan_);
  }

  /// Room for n waypoints, so the planning loop does not reallocate as the path grows.
  void reserve(std::size_t n) {
    plan_.q.reserve(n);
    plan_.hand.reserve(n);
    plan_.f_e.reserve(n);
    plan_.time.reserve(n);
  }

  Plan& plan() { return plan_; }

 private:
  const M& arm_;
  typename M::Task p0_;
  std::chrono::steady_clock::time_point start_;
  Plan plan_;
  TimingOptions timing_;
  bool retime_ = false;
};

/// True for finite options with max_joint_speed > 0 and min_duration >= 0.
inline bool valid_timing(const TimingOptions& t) {
  return t.max_joint_speed > 0.0 && std::isfinite(t.max_joint_speed) && t.min_duration >= 0.0 &&
         std::isfinite(t.min_duration);
}

/// p0 (m): task_dim entries, or empty for the origin; false for anything else.
template <int T>
bool read_p0(const fields::TaskVector& p0, Eigen::Matrix<double, T, 1>& out) {
  if (p0.size() == 0) {
    out.setZero();
    return true;
  }
  if (p0.size() != T || !p0.allFinite()) return false;
  out = p0;
  return true;
}

/// Checks that a baked CSEF is loaded (its D axes are the model's joints, rad, by type);
/// the error is one line.
template <int D>
Result<void> check_field(const runtime::Grid<D>& field) {
  if (field.empty()) return make_error("the baked CSEF grid is empty");
  return {};
}

std::string format_vector(const fields::JointVector& v);

/// The planners' start check (fields::check_within_limits on the model's limits).
template <fields::KinematicModel M>
Result<void> check_limits(const M& arm, const typename M::Joints& q, const char* what) {
  return fields::check_within_limits(arm.info(), q, what);
}

}  // namespace csef::planner::detail
