#include "csef/fields/tsef.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "csef/fields/ik_planar2.hpp"

namespace csef::fields {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// max f_e over the box Omega_0: every region's weighted distance is convex in q, so its
// maximum over a box is attained at a vertex.
double max_field_on_limits(const CsefDefinition& f, const ModelInfo& info) {
  const int n = info.dof;
  double best = -kInf;
  JointVector q(n);
  for (int mask = 0; mask < (1 << n); ++mask) {
    for (int i = 0; i < n; ++i) q[i] = (mask >> i) & 1 ? info.upper[i] : info.lower[i];
    best = std::max(best, evaluate(f, q).value);
  }
  return best;
}

double upper_limb_reach(const UpperLimb4& arm) {
  const double th = arm.info().lower[3] + kPi / 2.0;  // least flexion reaches furthest
  const ArmSegments& s = arm.segments();
  return std::hypot(s.forearm * std::sin(th), s.upper_arm + s.forearm * std::cos(th));
}

std::string validate_model(const PlanarArm2& arm) {
  if (!(arm.l1() > 0.0 && arm.l2() > 0.0) || !std::isfinite(arm.l1()) || !std::isfinite(arm.l2()))
    return "planar2: link lengths must be positive and finite";
  return {};
}

std::string validate_model(const UpperLimb4& arm) {
  const ArmSegments& s = arm.segments();
  if (!(s.upper_arm > 0.0 && s.forearm > 0.0) || !std::isfinite(s.upper_arm) ||
      !std::isfinite(s.forearm))
    return "upper_limb4: segment lengths must be positive and finite";
  const ModelInfo& info = arm.info();
  for (int j = 0; j < 3; ++j) {
    const double span = info.upper[j] - info.lower[j];
    if (!std::isfinite(span) || !(span > 0.0) || span > kTwoPi)
      return "upper_limb4: q" + std::to_string(j + 1) +
             " limits must be finite with 0 < upper - lower <= 2 pi";
  }
  if (!(info.lower[3] >= -kPi / 2.0 && info.upper[3] <= kPi / 2.0 && info.lower[3] < info.upper[3]))
    return "upper_limb4: q4 limits must satisfy -pi/2 <= lower < upper <= pi/2";
  return {};
}

}  // namespace

const ModelInfo& TsefDefinition::info() const noexcept {
  return std::visit([](const auto& m) -> const ModelInfo& { return m.info(); }, model);
}

std::string validate(const TsefDefinition& def) {
  if (std::string bad = std::visit([](const auto& m) { return validate_model(m); }, def.model);
      !bad.empty())
    return bad;
  const ModelInfo& info = def.info();
  if (std::string bad = validate(def.field); !bad.empty()) return "tsef field: " + bad;
  if (def.field.dim() != info.dof)
    return "tsef field: " + std::to_string(def.field.dim()) + " joints but " + info.name + " has " +
           std::to_string(info.dof);
  if (def.p0.size() != info.task_dim || !def.p0.allFinite())
    return "p0: needs " + std::to_string(info.task_dim) + " finite entries (m), got " +
           std::to_string(def.p0.size());
  if (!(def.damping >= 0.0) || !std::isfinite(def.damping))
    return "damping: must be finite and >= 0 (m)";
  if (def.swivel_samples < kMinSwivelSamples || def.swivel_samples > kMaxSwivelSamples)
    return "swivel_samples: " + std::to_string(def.swivel_samples) + ", need 16 to 1024";
  if (!(def.swivel_joint_step >= 0.01 && def.swivel_joint_step <= 1.0))
    return "swivel_joint_step: must be in [0.01, 1] rad";
  if (!std::isfinite(def.q_fill)) return "q_fill: must be finite";
  const double f_max = max_field_on_limits(def.field, info);
  if (!std::isfinite(def.penalty) || !(def.penalty > f_max))
    return "penalty: must be finite and above max f_e over the joint limits (" +
           std::to_string(f_max) + ")";
  return {};
}

void reach_box(const TsefDefinition& def, TaskVector& lower, TaskVector& upper) {
  const double r = std::visit(
      [](const auto& m) {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, PlanarArm2>)
          return m.l1() + m.l2();
        else
          return upper_limb_reach(m);
      },
      def.model);
  lower = def.p0.array() - r;
  upper = def.p0.array() + r;
}

TsefSolver::TsefSolver(TsefDefinition def)
    : def_(std::move(def)),
      error_(validate(def_)),
      sweep_(def_.swivel_samples, def_.swivel_joint_step) {}

TsefSample TsefSolver::not_ok(TsefStatus status) const noexcept {
  TsefSample s;
  s.status = status;
  const int dof = std::visit([](const auto& m) { return m.info().dof; }, def_.model);
  const int td = std::visit([](const auto& m) { return m.info().task_dim; }, def_.model);
  s.value = def_.penalty;
  s.runner_up = def_.penalty;
  s.q_star = JointVector::Constant(dof, def_.q_fill);
  s.gradient = TaskVector::Zero(td);
  return s;
}

TsefSample TsefSolver::solve(const TaskVector& p) const noexcept {
  if (!ok() || p.size() != def_.task_dim() || !p.allFinite())
    return not_ok(TsefStatus::InvalidInput);
  const TaskVector t = p - def_.p0;
  if (const auto* arm = std::get_if<PlanarArm2>(&def_.model))
    return solve_planar2(*arm, Eigen::Vector2d(t[0], t[1]));
  return solve_upper_limb(std::get<UpperLimb4>(def_.model), Eigen::Vector3d(t[0], t[1], t[2]));
}

TsefSample TsefSolver::solve_planar2(const PlanarArm2& arm,
                                     const Eigen::Vector2d& t) const noexcept {
  const Planar2Branches br = ik_planar2(arm, t);
  const ModelInfo& info = arm.info();
  // Per elbow branch, the representation q + 2 pi k inside the limits with the lowest f_e
  // (with the paper's [-pi, pi] limits there is one, or two equivalent ones at +-pi).
  double value[2] = {kInf, kInf};
  Eigen::Vector2d qbest[2];
  int kept = 0;
  int id[2] = {-1, -1};
  for (int b = 0; b < br.count; ++b) {
    double best = kInf;
    Eigen::Vector2d qb = Eigen::Vector2d::Zero();
    for (int k1 = -1; k1 <= 1; ++k1) {
      for (int k2 = -1; k2 <= 1; ++k2) {
        const Eigen::Vector2d q = br.q[b] + kTwoPi * Eigen::Vector2d(k1, k2);
        if (q[0] < info.lower[0] || q[0] > info.upper[0] || q[1] < info.lower[1] ||
            q[1] > info.upper[1])
          continue;
        const JointVector qv = q;
        const double v = evaluate(def_.field, qv).value;
        if (v < best) {
          best = v;
          qb = q;
        }
      }
    }
    if (best < kInf) {
      value[kept] = best;
      qbest[kept] = qb;
      id[kept] = br.id[b];
      ++kept;
    }
  }
  if (kept == 0) return not_ok(TsefStatus::Unreachable);
  const int w = (kept == 2 && value[1] < value[0]) ? 1 : 0;
  TsefSample s;
  s.status = TsefStatus::Ok;
  s.value = value[w];
  s.q_star = qbest[w];
  s.branch_count = kept;
  s.runner_up = kept == 2 ? value[1 - w] : def_.penalty;
  s.best_branch = id[w];
  const FieldSample fs = evaluate(def_.field, s.q_star);
  s.gradient = tsef_gradient(arm.jacobian(qbest[w]), fs.gradient, def_.damping, -1);
  s.fk_error = (arm.fk(qbest[w]) - t).norm();
  return s;
}

SwivelSolution TsefSolver::arcs(const TaskVector& p) const noexcept {
  SwivelSolution sol;
  const auto* arm = std::get_if<UpperLimb4>(&def_.model);
  if (!ok() || arm == nullptr || p.size() != 3 || !p.allFinite()) return sol;
  const TaskVector t = p - def_.p0;
  const SwivelFamily fam(*arm, Eigen::Vector3d(t[0], t[1], t[2]));
  solve_swivel(fam, sweep_, &def_.field, sol);
  return sol;
}

TsefSample TsefSolver::solve_upper_limb(const UpperLimb4& arm,
                                        const Eigen::Vector3d& t) const noexcept {
  const SwivelFamily fam(arm, t);  // exits at once outside the reachable shell
  if (!fam.reachable()) return not_ok(TsefStatus::Unreachable);
  SwivelSolution sol;
  solve_swivel(fam, sweep_, &def_.field, sol);
  if (!sol.reachable) return not_ok(TsefStatus::Unreachable);
  int w = 0;
  for (int i = 1; i < sol.count; ++i)
    if (sol.arcs[static_cast<std::size_t>(i)].value < sol.arcs[static_cast<std::size_t>(w)].value)
      w = i;
  double runner = kInf;
  for (int i = 0; i < sol.count; ++i)
    if (i != w) runner = std::min(runner, sol.arcs[static_cast<std::size_t>(i)].value);
  const SwivelArc& best = sol.arcs[static_cast<std::size_t>(w)];
  TsefSample s;
  s.status = TsefStatus::Ok;
  s.value = best.value;
  s.q_star = best.q;
  s.branch_count = sol.count;
  s.runner_up = sol.count >= 2 ? runner : def_.penalty;
  s.best_branch = best.branch;
  s.active_joint = best.active_joint;
  const FieldSample fs = evaluate(def_.field, s.q_star);
  s.gradient = tsef_gradient(arm.jacobian(best.q), fs.gradient, def_.damping, best.active_joint);
  s.fk_error = (arm.fk(best.q) - t).norm();
  return s;
}

}  // namespace csef::fields
