// OnlinePlanner<Model>: the interactive mode. Every control tick the robot passes the
// latest measured human posture and gets the next reference posture, one step of the
// Case 2 potential field towards the target posture q_d (or, without a target, one step of
// the Case 1 gradient flow). The planner replans from where the human actually is: it keeps
// no path, only the target, the options and the perturbation generator's state.
//
//   auto op = planner::OnlinePlanner<fields::PlanarArm2>::create(grid, arm, options);
//   op->set_target(q_d);                       // e.g. from planner::target_posture
//   loop: auto s = op->step(q_measured);       // noexcept, no allocation
//         send(s.q_ref);
#pragma once

#include <cmath>
#include <string>

#include "csef/planner/arm.hpp"
#include "csef/planner/case2.hpp"
#include "csef/planner/detail/potential_step.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::planner {

enum class OnlineStatus {
  Tracking = 0,      ///< q_ref is one step from the measured posture towards the goal
  Reached = 1,       ///< the measured posture is within tol_rad of q_d (q_ref = q_d), or
                     ///< without a target f_e <= case1_tolerance (q_ref = measured)
  InvalidInput = 2,  ///< non-finite measured posture: q_ref repeats the last reference
};

/// Stable snake_case name ("tracking", "reached", "invalid_input").
constexpr const char* to_string(OnlineStatus s) noexcept {
  switch (s) {
    case OnlineStatus::Tracking:
      return "tracking";
    case OnlineStatus::Reached:
      return "reached";
    case OnlineStatus::InvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

struct OnlineOptions {
  PotentialOptions potential;     ///< weights, step a (rad per tick), seed: as Case 2
  double tol_rad = 1e-3;          ///< |q - q_d| at which the target counts as reached (rad)
  fields::JointVector weights;    ///< Case 1 W (empty: all 1), used without a target
  double case1_tolerance = 1e-3;  ///< Case 1 goal f_e (weighted rad)
};

template <fields::KinematicModel Model>
class OnlinePlanner {
 public:
  static constexpr int D = Model::kDof;
  using Joints = typename Model::Joints;

  struct Step {
    Joints q_ref = Joints::Zero();  ///< next reference posture (rad), always finite
    OnlineStatus status = OnlineStatus::InvalidInput;
    double f_e = 0.0;       ///< baked f_e at the measured posture (weighted rad)
    double distance = 0.0;  ///< |q_measured - q_d| (rad); 0 without a target
    /// The measured posture was outside Omega_0 and was clamped into it before the step
    /// (f_e and distance are those of the clamped posture). Unlike the offline planners,
    /// which reject such a start, the online planner accepts it: a human may exceed the
    /// model's joint limits slightly, and the robot must still get a reference.
    bool clamped = false;
  };

  /// Validates the options (one-line errors) and keeps a reference to `field` and `arm`,
  /// which must outlive the planner. Not real-time.
  static Result<OnlinePlanner> create(const runtime::Grid<D>& field, const Model& arm,
                                      const OnlineOptions& options = {}) {
    if (field.empty()) return make_error("online planner: the baked CSEF grid is empty");
    if (const char* e = detail::check_potential(options.potential)) {
      return make_error(std::string("online planner: ") + e);
    }
    if (!(options.tol_rad >= 0.0) || !std::isfinite(options.tol_rad) ||
        !(options.case1_tolerance >= 0.0) || !std::isfinite(options.case1_tolerance)) {
      return make_error("online planner: tol_rad and case1_tolerance must be finite and >= 0");
    }
    Joints w = Joints::Ones();
    if (options.weights.size() != 0) {
      if (options.weights.size() != D || !options.weights.allFinite() ||
          (options.weights.array() <= 0.0).any()) {
        return make_error("online planner: weights need " + std::to_string(D) +
                          " positive finite entries");
      }
      w = options.weights;
    }
    return OnlinePlanner(field, arm, options, w);
  }

  /// Sets the target posture q_d (rad, clamped to Omega_0); false (target unchanged) when
  /// not finite. noexcept, no allocation.
  bool set_target(const Joints& q_d) noexcept {
    if (!q_d.allFinite()) return false;
    q_d_ = q_d.cwiseMax(lo_).cwiseMin(hi_);
    has_target_ = true;
    return true;
  }
  /// Back to Case 1 (gradient flow to Omega).
  void clear_target() noexcept { has_target_ = false; }
  bool has_target() const noexcept { return has_target_; }
  const Joints& target() const noexcept { return q_d_; }

  /// One tick: the next reference posture from the measured one (rad). noexcept, no heap.
  /// A measured posture outside Omega_0 is clamped into it (on purpose) and flagged in
  /// Step::clamped.
  Step step(const Joints& q_measured) noexcept {
    Step s;
    if (!q_measured.allFinite()) {
      s.q_ref = last_;
      return s;
    }
    const Joints q = q_measured.cwiseMax(lo_).cwiseMin(hi_);
    s.clamped = (q.array() != q_measured.array()).any();
    const runtime::Sample<D> f = field_->sample(q);
    s.f_e = f.value;
    if (has_target_) {
      s.distance = (q - q_d_).norm();
      if (s.distance <= options_.tol_rad) {
        s.q_ref = q_d_;
        s.status = OnlineStatus::Reached;
      } else {
        s.q_ref =
            detail::potential_step<D>(q, q_d_, f.gradient, lo_, hi_, options_.potential, rng_);
        s.status = OnlineStatus::Tracking;
      }
    } else {
      const Joints g_u = w_inv_.cwiseProduct(f.gradient);
      const double n = g_u.norm();
      if (f.value <= options_.case1_tolerance || !(n > 1e-12)) {
        s.q_ref = q;
        s.status = OnlineStatus::Reached;
      } else {
        const double a = std::min(options_.potential.step, f.value);
        s.q_ref =
            (q - a * w_inv_.cwiseProduct(g_u / n)).cwiseMax(lo_).cwiseMin(hi_);  // as case1.cpp
        s.status = OnlineStatus::Tracking;
      }
    }
    last_ = s.q_ref;
    return s;
  }

 private:
  OnlinePlanner(const runtime::Grid<D>& field, const Model& arm, const OnlineOptions& o,
                const Joints& w)
      : field_(&field),
        options_(o),
        lo_(lower_limits(arm)),
        hi_(upper_limits(arm)),
        w_inv_(w.cwiseInverse()),
        q_d_(Joints::Zero()),
        last_((lo_ + hi_) / 2),
        rng_(o.potential.seed) {}

  const runtime::Grid<D>* field_;
  OnlineOptions options_;
  Joints lo_, hi_, w_inv_, q_d_, last_;
  bool has_target_ = false;
  detail::Rng rng_;
};

}  // namespace csef::planner
