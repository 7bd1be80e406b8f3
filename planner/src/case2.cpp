#include "csef/planner/case2.hpp"
#include "csef/fields/numbers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <nlopt.hpp>

#include "csef/fields/models/planar2/ik_planar2.hpp"
#include "csef/planner/detail/potential_step.hpp"
#include "plan_builder.hpp"

namespace csef::planner {
namespace {
using fields::kTwoPi;

// A refined posture must reach the target to this (m): the exact IK is good to 1e-9.
constexpr double kIkTolerance = 1e-7;
// kCase2StallSteps steps without getting closer to q_d by kCase2Progress (rad) mean Stuck.
constexpr double kCase2Progress = 1e-12;
constexpr int kCase2StallSteps = 200;

struct Target {
  PlanStatus status = PlanStatus::InvalidInput;
  fields::JointVector q;
  std::string message;
};

// Nearest node of a baked q* layer at p; false when p is outside the grid's box (by more
// than half a cell) or the node is unreachable.
template <int T>
bool baked_seed(const BakedQStar<T>& baked, const Eigen::Matrix<double, T, 1>& p,
                fields::JointVector& seed) {
  if (baked.value.empty() || baked.joints.empty()) return false;
  std::size_t index = 0;
  std::size_t stride = 1;
  const auto& axes = baked.value.axes();
  for (int a = T - 1; a >= 0; --a) {
    const double x = (p[a] - axes[a].min) / axes[a].spacing();
    const long i = std::lround(x);
    if (!(x > -0.5 && x < axes[a].count - 0.5)) return false;
    index += static_cast<std::size_t>(i) * stride;
    stride *= static_cast<std::size_t>(axes[a].count);
  }
  if (!(baked.value.values()[index] < 0.5 * baked.penalty)) return false;
  seed.resize(static_cast<Eigen::Index>(baked.joints.size()));
  for (std::size_t j = 0; j < baked.joints.size(); ++j) {
    if (baked.joints[j].node_count() != baked.value.node_count()) return false;
    seed[static_cast<Eigen::Index>(j)] = baked.joints[j].values()[index];
  }
  return true;
}

// Planar arm: no self-motion, so refining inside the seed's branch means the exact
// closed-form IK of the branch (and 2 pi representation within Omega_0) nearest the seed.
bool refine(const fields::PlanarArm2& arm, const fields::CsefDefinition&, const Eigen::Vector2d& t,
            fields::JointVector& q) {
  const fields::Planar2Branches br = fields::ik_planar2(arm, t);
  const Eigen::Vector2d lo = lower_limits(arm);
  const Eigen::Vector2d hi = upper_limits(arm);
  const Eigen::Vector2d seed = q;
  double best = std::numeric_limits<double>::infinity();
  for (int b = 0; b < br.count; ++b) {
    for (int k1 = -1; k1 <= 1; ++k1) {
      for (int k2 = -1; k2 <= 1; ++k2) {
        const Eigen::Vector2d c = br.q[b] + kTwoPi * Eigen::Vector2d(k1, k2);
        if (((c - lo).array() < 0.0).any() || ((c - hi).array() > 0.0).any()) continue;
        if ((c - seed).norm() < best) {
          best = (c - seed).norm();
          q = c;
        }
      }
    }
  }
  return std::isfinite(best);
}

// Any other model (the upper limb): minimise f_e^2 / 2 on the self-motion manifold FK(q) = t
// from the seed by NLopt's SLSQP (local, so it keeps the seed's branch and swivel arc).
template <fields::KinematicModel M>
struct SelfMotionProblem {
  const M* arm;
  const fields::CsefDefinition* field;
  typename M::Task t;
};

template <fields::KinematicModel M>
double self_motion_objective(unsigned n, const double* x, double* grad, void* data) {
  const auto* pr = static_cast<const SelfMotionProblem<M>*>(data);
  fields::JointVector q(static_cast<Eigen::Index>(n));
  for (unsigned i = 0; i < n; ++i) q[i] = x[i];
  const fields::FieldSample s = fields::evaluate(*pr->field, q);
  if (grad) {
    for (unsigned i = 0; i < n; ++i) grad[i] = s.value * s.gradient[i];
  }
  return 0.5 * s.value * s.value;
}

template <fields::KinematicModel M>
void self_motion_constraint(unsigned m, double* result, unsigned n, const double* x, double* grad,
                            void* data) {
  const auto* pr = static_cast<const SelfMotionProblem<M>*>(data);
  const typename M::Joints q = Eigen::Map<const typename M::Joints>(x);
  const typename M::Task r = pr->arm->fk(q) - pr->t;
  for (unsigned i = 0; i < m; ++i) result[i] = r[i];
  if (grad) {
    const typename M::Jacobian j = pr->arm->jacobian(q);
    for (unsigned i = 0; i < m; ++i) {
      for (unsigned k = 0; k < n; ++k) grad[i * n + k] = j(i, k);
    }
  }
}

template <fields::KinematicModel M>
bool refine(const M& arm, const fields::CsefDefinition& field, const typename M::Task& t,
            fields::JointVector& q) {
  constexpr int D = M::kDof;
  SelfMotionProblem<M> pr{&arm, &field, t};
  nlopt::opt opt(nlopt::LD_SLSQP, D);
  const typename M::Joints lo = lower_limits(arm);
  const typename M::Joints hi = upper_limits(arm);
  opt.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + D));
  opt.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + D));
  opt.set_min_objective(self_motion_objective<M>, &pr);
  opt.add_equality_mconstraint(self_motion_constraint<M>, &pr,
                               std::vector<double>(M::kTaskDim, 1e-10));
  opt.set_xtol_abs(1e-10);
  opt.set_ftol_abs(1e-14);
  opt.set_maxeval(200);
  std::vector<double> x(q.data(), q.data() + D);
  for (int i = 0; i < D; ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  double f = 0.0;
  try {
    (void)opt.optimize(x, f);
  } catch (const std::exception&) {
    return false;  // NLopt signals failures (roundoff, invalid args) by exceptions
  }
  const typename M::Joints r = Eigen::Map<const typename M::Joints>(x.data());
  if (!r.allFinite() || (arm.fk(r) - t).norm() > kIkTolerance) return false;
  q = r;
  return true;
}

// q_d for target p on ik's model `arm`.
template <fields::KinematicModel M>
Target solve_target(const M& arm, const fields::TsefSolver& ik, const fields::TaskVector& p,
                    const BakedQStar<M::kTaskDim>* baked) {
  using Task = typename M::Task;
  Target out;
  if (!ik.ok()) {
    out.message = "invalid TSEF definition: " + ik.error();
    return out;
  }
  if (p.size() != M::kTaskDim || !p.allFinite()) {
    out.message = "target p must have " + std::to_string(M::kTaskDim) + " finite entries (m)";
    return out;
  }
  const Task pt = p;
  const Task t = pt - Task(ik.definition().p0);
  if (baked) {
    fields::JointVector seed;
    if (baked->joints.size() != static_cast<std::size_t>(M::kDof)) {
      out.message = "baked q* has " + std::to_string(baked->joints.size()) +
                    " joint layers, the model has " + std::to_string(M::kDof);
      return out;
    }
    if (baked_seed(*baked, pt, seed) && refine(arm, ik.definition().field, t, seed)) {
      out.status = PlanStatus::Reached;
      out.q = seed;
      return out;
    }
    // Outside the bake, an unreachable node next to a reachable p, or a failed local solve:
    // the exact solver decides.
  }
  const fields::TsefSample s = ik.solve(p);
  if (s.status == fields::TsefStatus::Unreachable) {
    out.status = PlanStatus::Unreachable;
    out.message = "target " + detail::format_vector(fields::JointVector(p)) +
                  " m is outside the arm's reach within its joint limits";
    return out;
  }
  if (s.status != fields::TsefStatus::Ok) {
    out.message =
        "the TSEF solver rejected target " + detail::format_vector(fields::JointVector(p));
    return out;
  }
  out.status = PlanStatus::Reached;
  out.q = s.q_star;
  return out;
}

template <fields::KinematicModel M>
Plan walk(const runtime::Grid<M::kDof>& field, const M& arm, const typename M::Task& p0,
          const fields::JointVector& q0_in, const fields::JointVector& q_d_in,
          const Case2Options& o, const char* name, const std::string& pre_error,
          PlanStatus pre_status, const fields::TaskVector* p_target = nullptr) {
  constexpr int D = M::kDof;
  using J = typename M::Joints;
  using Task = typename M::Task;
  detail::PlanBuilder<M> b(name, arm, p0);
  if (!pre_error.empty()) return b.finish(pre_status, 0, "case 2: " + pre_error);
  if (const Result<void> e = detail::check_field(field); !e) {
    return b.finish(PlanStatus::InvalidInput, 0, "case 2: " + e.error());
  }
  if (q0_in.size() != D || !q0_in.allFinite()) {
    return b.finish(PlanStatus::InvalidInput, 0,
                    "case 2: start posture q0 " + detail::format_vector(q0_in) + " must have " +
                        std::to_string(D) + " finite entries (rad)");
  }
  if (q_d_in.size() != D || !q_d_in.allFinite()) {
    return b.finish(PlanStatus::InvalidInput, 0,
                    "case 2: target posture " + detail::format_vector(q_d_in) + " must have " +
                        std::to_string(D) + " finite entries (rad)");
  }
  if (const char* e = detail::check_potential(o.potential)) {
    return b.finish(PlanStatus::InvalidInput, 0, std::string("case 2: ") + e);
  }
  if (!(o.tol_m >= 0.0) || !(o.tol_rad >= 0.0) || !std::isfinite(o.tol_m) ||
      !std::isfinite(o.tol_rad) || o.max_iterations < 1) {
    return b.finish(PlanStatus::InvalidInput, 0,
                    "case 2: tol_m and tol_rad must be finite and >= 0, max_iterations >= 1");
  }
  if (!detail::valid_timing(o.timing)) {
    return b.finish(PlanStatus::InvalidInput, 0,
                    "case 2: timing needs max_joint_speed > 0 (rad/s) and min_duration >= 0 (s)");
  }
  b.set_timing(o.timing);
  const J lo = lower_limits(arm);
  const J hi = upper_limits(arm);
  const J q_d = J(q_d_in).cwiseMax(lo).cwiseMin(hi);
  // The goal point: the caller's target (Case 2), else FK of the target posture.
  const Task p = p_target ? Task(*p_target) : Task(p0 + arm.fk(q_d));
  J q = q0_in;
  if (const Result<void> e = detail::check_limits(arm, q, "start posture q0"); !e) {
    return b.finish(PlanStatus::InvalidInput, 0, "case 2: " + e.error());
  }
  b.plan().q_target = to_joint_vector(q_d);
  // Each step closes at least ~0.3 a of the distance (docs/planner.md); 2 |q0 - q_d| / a
  // waypoints cover a typical path without a reallocation.
  b.reserve(static_cast<std::size_t>(
      std::min<double>(o.max_iterations, 2.0 * (q - q_d).norm() / o.potential.step) + 2.0));
  detail::Rng rng(o.potential.seed);
  runtime::Sample<D> s = field.sample(q);
  b.add(q, s.value);
  double dist = (q - q_d).norm();  // |q - q_d| of the current waypoint (rad)
  double best = dist;
  int stalled = 0;
  for (int it = 0;; ++it) {
    if (dist <= o.tol_rad && (p0 + arm.fk(q) - p).norm() <= o.tol_m) {
      return b.finish(PlanStatus::Reached, it);
    }
    if (it == o.max_iterations) {
      return b.finish(PlanStatus::MaxIterations, it,
                      "case 2: " + std::to_string(it) + " steps, still " + std::to_string(dist) +
                          " rad from the target posture");
    }
    q = detail::potential_step<D>(q, q_d, s.gradient, lo, hi, o.potential, rng);
    s = field.sample(q);
    b.add(q, s.value);
    dist = (q - q_d).norm();
    if (dist < best - kCase2Progress) {
      best = dist;
      stalled = 0;
    } else if (++stalled >= kCase2StallSteps) {
      return b.finish(PlanStatus::Stuck, it + 1,
                      "case 2: no progress towards the target posture for " +
                          std::to_string(kCase2StallSteps) +
                          " steps (w_goal <= w_grad + w_noise?)");
    }
  }
}

}  // namespace

template <std::size_t N>
Result<BakedQStar<static_cast<int>(N)>> make_baked_q_star(
    const std::array<runtime::Axis, N>& axes, std::vector<float> value,
    const std::vector<float>& q_star, int dof, double penalty) {
  constexpr int T = static_cast<int>(N);
  if (dof < 1 || dof > fields::kMaxDof) {
    return make_error("baked q*: dof " + std::to_string(dof) + " must be 1..7");
  }
  const std::size_t nodes = value.size();
  if (q_star.size() != nodes * static_cast<std::size_t>(dof)) {
    return make_error("baked q*: layer 'q_star' has " + std::to_string(q_star.size()) +
                      " values, expected " + std::to_string(nodes) + " nodes x " +
                      std::to_string(dof));
  }
  if (!(penalty > 0.0) || !std::isfinite(penalty)) {
    return make_error("baked q*: penalty " + std::to_string(penalty) + " must be finite and > 0");
  }
  BakedQStar<T> out;
  out.penalty = penalty;
  auto v = runtime::Grid<T>::create(axes, std::move(value));
  if (!v) return make_error("baked q*: layer 'value': " + v.error());
  out.value = std::move(*v);
  for (int j = 0; j < dof; ++j) {
    std::vector<float> layer(nodes);
    for (std::size_t i = 0; i < nodes; ++i)
      layer[i] = q_star[i * static_cast<std::size_t>(dof) + j];
    auto g = runtime::Grid<T>::create(axes, std::move(layer));
    if (!g)
      return make_error("baked q*: layer 'q_star' joint " + std::to_string(j) + ": " + g.error());
    out.joints.push_back(std::move(*g));
  }
  return out;
}


// One per task dimension (not per model: any model of that task dimension shares it).
#define CSEF_PLANNER_INSTANTIATE_BAKED_Q_STAR(T)                                     \
  template Result<BakedQStar<T>> make_baked_q_star<T>(const std::array<runtime::Axis, T>&, \
                                                      std::vector<float>,                  \
                                                      const std::vector<float>&, int, double);
CSEF_PLANNER_INSTANTIATE_BAKED_Q_STAR(1)
CSEF_PLANNER_INSTANTIATE_BAKED_Q_STAR(2)
CSEF_PLANNER_INSTANTIATE_BAKED_Q_STAR(3)
#undef CSEF_PLANNER_INSTANTIATE_BAKED_Q_STAR
static_assert(fields::kMaxTaskDim == 3, "make_baked_q_star: instantiate every task dimension");

namespace detail {

std::string model_mismatch(const fields::TsefSolver& ik, int field_dof, int bake_dim) {
  const fields::TsefDefinition& def = ik.definition();
  if (field_dof > 0) {
    return "the TSEF solver's model (" + def.info().name + ") has " +
           std::to_string(def.dof()) + " joints, the planner expects " +
           std::to_string(field_dof);
  }
  return "the TSEF solver's model (" + def.info().name + ") has " +
         std::to_string(def.task_dim()) + " task axes, the baked q* " + std::to_string(bake_dim);
}

Plan case2_mismatch(const fields::TsefSolver& ik, int field_dof, int bake_dim) {
  Plan plan;
  plan.planner = "csef_case2";
  plan.status = PlanStatus::InvalidInput;
  plan.message = "case 2: " + model_mismatch(ik, field_dof, bake_dim);
  return plan;
}

template <fields::KinematicModel M>
Result<fields::JointVector> target_posture_for(const M& arm, const fields::TsefSolver& ik,
                                               const fields::TaskVector& p,
                                               const BakedQStar<M::kTaskDim>* baked) {
  Target t = solve_target(arm, ik, p, baked);
  if (t.status != PlanStatus::Reached) return make_error(t.message);
  return t.q;
}

template <fields::KinematicModel M>
Plan plan_case2_for(const M& arm, const runtime::Grid<M::kDof>& field,
                    const fields::TsefSolver& ik, const fields::JointVector& q0,
                    const fields::TaskVector& p, const Case2Options& o,
                    const BakedQStar<M::kTaskDim>* baked) {
  const auto start = std::chrono::steady_clock::now();
  const Target target = solve_target(arm, ik, p, baked);
  typename M::Task p0 = M::Task::Zero();
  if (ik.definition().p0.size() == M::kTaskDim) p0 = ik.definition().p0;
  const bool reached = target.status == PlanStatus::Reached;
  const fields::JointVector q_d = reached ? target.q : fields::JointVector::Zero(M::kDof);
  Plan plan = walk<M>(field, arm, p0, q0, q_d, o, "csef_case2",
                      reached ? std::string() : target.message, target.status,
                      reached ? &p : nullptr);
  // Include the target-posture solve in the planner's time.
  plan.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

}  // namespace detail

Result<fields::JointVector> target_posture(const fields::TsefSolver& ik,
                                           const fields::TaskVector& p) {
  // No bake: the solver's model alone decides.
  return fields::with_model(ik.definition().model, [&]<class M>(const M& arm) {
    return detail::target_posture_for(arm, ik, p,
                                      static_cast<const BakedQStar<M::kTaskDim>*>(nullptr));
  });
}

template <fields::KinematicModel M>
Plan plan_to_posture(const runtime::Grid<M::kDof>& field, const M& arm,
                     const fields::TaskVector& p0, const fields::JointVector& q0,
                     const fields::JointVector& q_d, const Case2Options& options) {
  typename M::Task p;
  const bool ok = detail::read_p0<M::kTaskDim>(p0, p);
  return walk<M>(field, arm, ok ? p : M::Task::Zero(), q0, q_d, options, "csef_posture",
                 ok ? "" : "p0 must have " + std::to_string(M::kTaskDim) + " finite entries (m)",
                 PlanStatus::InvalidInput);
}

// The library's instantiations: one per registered model.
#define CSEF_PLANNER_INSTANTIATE_CASE2(M)                                                     \
  template Result<fields::JointVector> detail::target_posture_for<M>(                         \
      const M&, const fields::TsefSolver&, const fields::TaskVector&,                         \
      const BakedQStar<M::kTaskDim>*);                                                        \
  template Plan detail::plan_case2_for<M>(const M&, const runtime::Grid<M::kDof>&,            \
                                          const fields::TsefSolver&, const fields::JointVector&, \
                                          const fields::TaskVector&, const Case2Options&,      \
                                          const BakedQStar<M::kTaskDim>*);                    \
  template Plan plan_to_posture<M>(const runtime::Grid<M::kDof>&, const M&,                   \
                                   const fields::TaskVector&, const fields::JointVector&,     \
                                   const fields::JointVector&, const Case2Options&);
CSEF_FIELDS_REGISTERED_MODELS(CSEF_PLANNER_INSTANTIATE_CASE2)
#undef CSEF_PLANNER_INSTANTIATE_CASE2

}  // namespace csef::planner
