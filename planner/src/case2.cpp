#include "csef/planner/case2.hpp"
#include "csef/fields/numbers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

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

template <class Model>
const Model* model_of(const fields::TsefSolver& ik) {
  return std::get_if<Model>(&ik.definition().model);
}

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

// Upper limb: minimise f_e^2 / 2 on the self-motion manifold FK(q) = t from the seed by
// NLopt's SLSQP (local, so it keeps the seed's branch and swivel arc).
struct LimbProblem {
  const fields::UpperLimb4* arm;
  const fields::CsefDefinition* field;
  Eigen::Vector3d t;
};

double limb_objective(unsigned n, const double* x, double* grad, void* data) {
  const auto* pr = static_cast<const LimbProblem*>(data);
  fields::JointVector q(static_cast<Eigen::Index>(n));
  for (unsigned i = 0; i < n; ++i) q[i] = x[i];
  const fields::FieldSample s = fields::evaluate(*pr->field, q);
  if (grad) {
    for (unsigned i = 0; i < n; ++i) grad[i] = s.value * s.gradient[i];
  }
  return 0.5 * s.value * s.value;
}

void limb_constraint(unsigned m, double* result, unsigned n, const double* x, double* grad,
                     void* data) {
  const auto* pr = static_cast<const LimbProblem*>(data);
  const Eigen::Vector4d q(x[0], x[1], x[2], x[3]);
  const Eigen::Vector3d r = pr->arm->fk(q) - pr->t;
  for (unsigned i = 0; i < m; ++i) result[i] = r[i];
  if (grad) {
    const Eigen::Matrix<double, 3, 4> j = pr->arm->jacobian(q);
    for (unsigned i = 0; i < m; ++i) {
      for (unsigned k = 0; k < n; ++k) grad[i * n + k] = j(i, k);
    }
  }
}

bool refine(const fields::UpperLimb4& arm, const fields::CsefDefinition& field,
            const Eigen::Vector3d& t, fields::JointVector& q) {
  LimbProblem pr{&arm, &field, t};
  nlopt::opt opt(nlopt::LD_SLSQP, 4);
  const Eigen::Vector4d lo = lower_limits(arm);
  const Eigen::Vector4d hi = upper_limits(arm);
  opt.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + 4));
  opt.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + 4));
  opt.set_min_objective(limb_objective, &pr);
  opt.add_equality_mconstraint(limb_constraint, &pr, std::vector<double>(3, 1e-10));
  opt.set_xtol_abs(1e-10);
  opt.set_ftol_abs(1e-14);
  opt.set_maxeval(200);
  std::vector<double> x(q.data(), q.data() + 4);
  for (int i = 0; i < 4; ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  double f = 0.0;
  try {
    (void)opt.optimize(x, f);
  } catch (const std::exception&) {
    return false;  // NLopt signals failures (roundoff, invalid args) by exceptions
  }
  const Eigen::Vector4d r(x[0], x[1], x[2], x[3]);
  if (!r.allFinite() || (arm.fk(r) - t).norm() > kIkTolerance) return false;
  q = r;
  return true;
}

template <class Model, int T>
Target solve_target(const fields::TsefSolver& ik, const fields::TaskVector& p,
                    const BakedQStar<T>* baked) {
  using A = Arm<Model>;
  Target out;
  const Model* arm = model_of<Model>(ik);
  if (!arm) {
    out.message = "the TSEF solver's model (" + ik.definition().info().name + ") has " +
                  std::to_string(ik.definition().dof()) + " joints, the planner expects " +
                  std::to_string(A::kDof);
    return out;
  }
  if (!ik.ok()) {
    out.message = "invalid TSEF definition: " + ik.error();
    return out;
  }
  if (p.size() != A::kTaskDim || !p.allFinite()) {
    out.message = "target p must have " + std::to_string(A::kTaskDim) + " finite entries (m)";
    return out;
  }
  const typename A::Task pt = p;
  const typename A::Task t = pt - typename A::Task(ik.definition().p0);
  if (baked) {
    fields::JointVector seed;
    if (baked->joints.size() != static_cast<std::size_t>(A::kDof)) {
      out.message = "baked q* has " + std::to_string(baked->joints.size()) +
                    " joint layers, the model has " + std::to_string(A::kDof);
      return out;
    }
    if (baked_seed(*baked, pt, seed) && refine(*arm, ik.definition().field, t, seed)) {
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

template <class Model>
Plan walk(const runtime::Grid<Arm<Model>::kDof>& field, const Model& arm,
          const typename Arm<Model>::Task& p0, const fields::JointVector& q0_in,
          const fields::JointVector& q_d_in, const Case2Options& o, const char* name,
          const std::string& pre_error, PlanStatus pre_status,
          const fields::TaskVector* p_target = nullptr) {
  using A = Arm<Model>;
  constexpr int D = A::kDof;
  using J = typename A::Joints;
  detail::PlanBuilder<Model> b(name, arm, p0);
  if (!pre_error.empty()) return b.finish(pre_status, 0, "case 2: " + pre_error);
  if (const std::string e = detail::check_field(field); !e.empty()) {
    return b.finish(PlanStatus::InvalidInput, 0, "case 2: " + e);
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
  const typename A::Task p =
      p_target ? typename A::Task(*p_target) : typename A::Task(p0 + A::fk(arm, q_d));
  J q = q0_in;
  if (const std::string e = detail::check_limits(arm, q, "start posture q0"); !e.empty()) {
    return b.finish(PlanStatus::InvalidInput, 0, "case 2: " + e);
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
    if (dist <= o.tol_rad && (p0 + A::fk(arm, q) - p).norm() <= o.tol_m) {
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

template <class Model, int T>
Plan case2(const runtime::Grid<Arm<Model>::kDof>& field, const fields::TsefSolver& ik,
           const fields::JointVector& q0, const fields::TaskVector& p, const Case2Options& o,
           const BakedQStar<T>* baked) {
  using A = Arm<Model>;
  const auto start = std::chrono::steady_clock::now();
  const Target target = solve_target<Model, T>(ik, p, baked);
  const Model* arm = model_of<Model>(ik);
  static const Model kFallback{};  // only to label an InvalidInput plan
  typename A::Task p0 = A::Task::Zero();
  if (arm && ik.definition().p0.size() == A::kTaskDim) p0 = ik.definition().p0;
  const fields::JointVector q_d =
      target.status == PlanStatus::Reached ? target.q : fields::JointVector::Zero(A::kDof);
  Plan plan = walk<Model>(field, arm ? *arm : kFallback, p0, q0, q_d, o, "csef_case2",
                          target.status == PlanStatus::Reached ? std::string() : target.message,
                          target.status, target.status == PlanStatus::Reached ? &p : nullptr);
  // Include the target-posture solve in the planner's time.
  plan.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

template <int T>
Result<BakedQStar<T>> make_baked(const std::array<runtime::Axis, T>& axes, std::vector<float> value,
                                 const std::vector<float>& q_star, int dof, double penalty) {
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

}  // namespace

Result<BakedQStar<2>> make_baked_q_star(const std::array<runtime::Axis, 2>& axes,
                                        std::vector<float> value, const std::vector<float>& q_star,
                                        int dof, double penalty) {
  return make_baked<2>(axes, std::move(value), q_star, dof, penalty);
}

Result<BakedQStar<3>> make_baked_q_star(const std::array<runtime::Axis, 3>& axes,
                                        std::vector<float> value, const std::vector<float>& q_star,
                                        int dof, double penalty) {
  return make_baked<3>(axes, std::move(value), q_star, dof, penalty);
}

Result<fields::JointVector> target_posture(const fields::TsefSolver& ik,
                                           const fields::TaskVector& p) {
  // The solver's model picks the task dimension; no bake either way.
  if (std::holds_alternative<fields::UpperLimb4>(ik.definition().model)) {
    return target_posture(ik, p, static_cast<const BakedQStar<3>*>(nullptr));
  }
  return target_posture(ik, p, static_cast<const BakedQStar<2>*>(nullptr));
}

Result<fields::JointVector> target_posture(const fields::TsefSolver& ik,
                                           const fields::TaskVector& p,
                                           const BakedQStar<2>* baked) {
  Target t = solve_target<fields::PlanarArm2, 2>(ik, p, baked);
  if (t.status != PlanStatus::Reached) return make_error(t.message);
  return t.q;
}

Result<fields::JointVector> target_posture(const fields::TsefSolver& ik,
                                           const fields::TaskVector& p,
                                           const BakedQStar<3>* baked) {
  Target t = solve_target<fields::UpperLimb4, 3>(ik, p, baked);
  if (t.status != PlanStatus::Reached) return make_error(t.message);
  return t.q;
}

Plan plan_case2(const runtime::Grid<2>& field, const fields::TsefSolver& ik,
                const fields::JointVector& q0, const fields::TaskVector& p,
                const Case2Options& options, const BakedQStar<2>* baked) {
  return case2<fields::PlanarArm2, 2>(field, ik, q0, p, options, baked);
}

Plan plan_case2(const runtime::Grid<4>& field, const fields::TsefSolver& ik,
                const fields::JointVector& q0, const fields::TaskVector& p,
                const Case2Options& options, const BakedQStar<3>* baked) {
  return case2<fields::UpperLimb4, 3>(field, ik, q0, p, options, baked);
}

Plan plan_to_posture(const runtime::Grid<2>& field, const fields::PlanarArm2& arm,
                     const fields::TaskVector& p0, const fields::JointVector& q0,
                     const fields::JointVector& q_d, const Case2Options& options) {
  Eigen::Vector2d p;
  const bool ok = detail::read_p0<2>(p0, p);
  return walk<fields::PlanarArm2>(field, arm, ok ? p : Eigen::Vector2d::Zero(), q0, q_d, options,
                                  "csef_posture", ok ? "" : "p0 must have 2 finite entries (m)",
                                  PlanStatus::InvalidInput);
}

Plan plan_to_posture(const runtime::Grid<4>& field, const fields::UpperLimb4& arm,
                     const fields::TaskVector& p0, const fields::JointVector& q0,
                     const fields::JointVector& q_d, const Case2Options& options) {
  Eigen::Vector3d p;
  const bool ok = detail::read_p0<3>(p0, p);
  return walk<fields::UpperLimb4>(field, arm, ok ? p : Eigen::Vector3d::Zero(), q0, q_d, options,
                                  "csef_posture", ok ? "" : "p0 must have 3 finite entries (m)",
                                  PlanStatus::InvalidInput);
}

}  // namespace csef::planner
