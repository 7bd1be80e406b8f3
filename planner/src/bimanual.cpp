#include "csef/planner/bimanual.hpp"

#include <chrono>
#include <cmath>

#include <Eigen/Core>
#include <nlopt.hpp>

#include "csef/planner/arm.hpp"
#include "csef/planner/detail/potential_step.hpp"
#include "csef/planner/detail/step_qp.hpp"
#include "plan_builder.hpp"

namespace csef::planner {
namespace {

using Joints4 = fields::UpperLimb4::Joints;
using detail::Vec8;

// Newton projections onto c = 0 after the QP step; each squares the error, so two or three
// reach rounding from the QP's O(|d|^2) linearisation error.
constexpr int kProjections = 5;

struct Side {
  const fields::UpperLimb4* arm = nullptr;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Joints4 lo, hi;
  Eigen::Vector3d hand(const Joints4& q) const { return p0 + arm->fk(q); }
};

// Coupling c(q) = |p_r - p_l| - d and its gradient over (q_l, q_r).
double coupling(const Side& l, const Side& r, const Joints4& ql, const Joints4& qr, double d,
                Vec8* grad) {
  const Eigen::Vector3d v = r.hand(qr) - l.hand(ql);
  const double n = v.norm();
  if (grad) {
    const Eigen::Vector3d u = n > 0.0 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
    grad->head<4>() = -(u.transpose() * l.arm->jacobian(ql)).transpose();
    grad->tail<4>() = (u.transpose() * r.arm->jacobian(qr)).transpose();
  }
  return n - d;
}

struct QpData {
  Vec8 du;
  Vec8 a;
  double c;
};

double qp_objective(unsigned, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const QpData*>(data);
  const Eigen::Map<const Vec8> v(x);
  const Vec8 e = v - d->du;
  if (grad) Eigen::Map<Vec8>{grad} = 2.0 * e;
  return e.squaredNorm();
}

double qp_constraint(unsigned, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const QpData*>(data);
  const Eigen::Map<const Vec8> v(x);
  if (grad) Eigen::Map<Vec8>{grad} = d->a;
  return d->c + d->a.dot(v);
}

std::string side_error(const fields::TsefSolver& ik, fields::Side want, const char* which) {
  const auto* arm = fields::model_as<fields::UpperLimb4>(ik.definition().model);
  if (!arm) {
    return std::string(which) + " arm: the solver's model is " + ik.definition().info().name +
           ", bimanual planning needs the 4-DoF upper limb";
  }
  if (!ik.ok()) return std::string(which) + " arm: invalid TSEF definition: " + ik.error();
  if (arm->side() != want) {
    return std::string(which) + " arm: the field is for the " +
           (arm->side() == fields::Side::Left ? "left" : "right") + " arm (left/right swapped?)";
  }
  if (ik.definition().p0.size() != 3) return std::string(which) + " arm: p0 needs 3 entries";
  return {};
}

}  // namespace

namespace detail {

// The step closest to du with the linearised coupling and the joint limits. Exact KKT
// solution of the equality-only QP when it respects the bounds (then it is the QP's
// optimum too, the QP being convex); else NLopt SLSQP on the bounded QP. False if neither
// gives a feasible step.
bool coupled_step_qp(const Vec8& du, const Vec8& a, double c, const Vec8& lo, const Vec8& hi,
                     Vec8& d) {
  const double aa = a.squaredNorm();
  if (!(aa > 1e-24)) return false;
  d = du - a * ((a.dot(du) + c) / aa);
  if (((d - lo).array() >= 0.0).all() && ((d - hi).array() <= 0.0).all()) return true;
  QpData data{du, a, c};
  nlopt::opt opt(nlopt::LD_SLSQP, 8);
  opt.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + 8));
  opt.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + 8));
  opt.set_min_objective(qp_objective, &data);
  opt.add_equality_constraint(qp_constraint, &data, 1e-12);
  opt.set_xtol_abs(1e-12);
  opt.set_maxeval(100);
  std::vector<double> x(8);
  const Vec8 start = du.cwiseMax(lo).cwiseMin(hi);
  for (int i = 0; i < 8; ++i) x[i] = start[i];
  double f = 0.0;
  try {
    (void)opt.optimize(x, f);
  } catch (const std::exception&) {
    return false;
  }
  d = Eigen::Map<const Vec8>(x.data());
  return d.allFinite() && std::abs(c + a.dot(d)) < 1e-9;
}

}  // namespace detail

BimanualPlan plan_bimanual(const runtime::Grid<4>& left_field, const fields::TsefSolver& left_ik,
                           const runtime::Grid<4>& right_field, const fields::TsefSolver& right_ik,
                           const fields::JointVector& q0_l, const fields::JointVector& q0_r,
                           const fields::TaskVector& p_l, const fields::TaskVector& p_r,
                           const BimanualOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  BimanualPlan out;
  out.left.planner = "csef_bimanual_left";
  out.right.planner = "csef_bimanual_right";
  auto finish = [&](PlanStatus s, int it, std::string msg) {
    // One time base for both arms: the arc length of the 8-joint path.
    std::vector<double> arc(out.left.q.size(), 0.0);
    for (std::size_t k = 1; k < arc.size(); ++k) {
      arc[k] = arc[k - 1] + std::hypot((out.left.q[k] - out.left.q[k - 1]).norm(),
                                       (out.right.q[k] - out.right.q[k - 1]).norm());
    }
    out.left.time = out.right.time = time_stamps(arc, o.timing);
    out.status = out.left.status = out.right.status = s;
    out.iterations = out.left.iterations = out.right.iterations = it;
    out.message = out.left.message = out.right.message = std::move(msg);
    out.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.left.wall_time_s = out.right.wall_time_s = out.wall_time_s;
    return std::move(out);
  };
  for (const std::string& e : {side_error(left_ik, fields::Side::Left, "left"),
                               side_error(right_ik, fields::Side::Right, "right")}) {
    if (!e.empty()) return finish(PlanStatus::InvalidInput, 0, "bimanual: " + e);
  }
  if (left_field.empty() || right_field.empty()) {
    return finish(PlanStatus::InvalidInput, 0, "bimanual: a baked CSEF grid is empty");
  }
  if (q0_l.size() != 4 || q0_r.size() != 4 || !q0_l.allFinite() || !q0_r.allFinite()) {
    return finish(PlanStatus::InvalidInput, 0,
                  "bimanual: start postures need 4 finite entries each (rad)");
  }
  if (const char* e = detail::check_potential(o.potential)) {
    return finish(PlanStatus::InvalidInput, 0, std::string("bimanual: ") + e);
  }
  if (!(o.eps > 0.0) || !std::isfinite(o.eps) || !(o.tol_m >= 0.0) || !(o.tol_rad >= 0.0) ||
      o.max_iterations < 1 || std::isinf(o.d_task) || o.d_task <= 0.0 ||
      !detail::valid_timing(o.timing)) {
    return finish(PlanStatus::InvalidInput, 0,
                  "bimanual: eps must be > 0, tolerances >= 0, max_iterations >= 1, d_task > 0 "
                  "or NaN, max_joint_speed > 0, min_duration >= 0");
  }
  Side l, r;
  // side_error() above has checked that both solvers hold the upper limb.
  l.arm = fields::model_as<fields::UpperLimb4>(left_ik.definition().model);
  r.arm = fields::model_as<fields::UpperLimb4>(right_ik.definition().model);
  l.p0 = left_ik.definition().p0;
  r.p0 = right_ik.definition().p0;
  l.lo = lower_limits(*l.arm);
  l.hi = upper_limits(*l.arm);
  r.lo = lower_limits(*r.arm);
  r.hi = upper_limits(*r.arm);
  Joints4 ql = q0_l;
  Joints4 qr = q0_r;
  for (const Result<void>& e : {detail::check_limits(*l.arm, ql, "left start posture"),
                                detail::check_limits(*r.arm, qr, "right start posture")}) {
    if (!e) return finish(PlanStatus::InvalidInput, 0, "bimanual: " + e.error());
  }
  const double d = std::isnan(o.d_task) ? (r.hand(qr) - l.hand(ql)).norm() : o.d_task;
  out.d_task = d;
  if (!(d > 0.0))
    return finish(PlanStatus::InvalidInput, 0, "bimanual: the hands coincide at the start");
  if (const double c0 = std::abs(coupling(l, r, ql, qr, d, nullptr)); !(c0 < o.eps)) {
    return finish(PlanStatus::InvalidInput, 0,
                  "bimanual: the start violates the coupling by " + std::to_string(c0) + " m");
  }
  if (p_l.size() != 3 || p_r.size() != 3 || !p_l.allFinite() || !p_r.allFinite()) {
    return finish(PlanStatus::InvalidInput, 0, "bimanual: targets need 3 finite entries (m)");
  }
  if (const double gap = (Eigen::Vector3d(p_r) - Eigen::Vector3d(p_l)).norm();
      !(std::abs(gap - d) < o.eps)) {
    return finish(PlanStatus::Infeasible, 0,
                  "bimanual: the targets are " + std::to_string(gap) + " m apart, d_task is " +
                      std::to_string(d) + " m");
  }
  // Target postures: the problem separates per arm (both targets are fixed).
  auto tl = target_posture(left_ik, p_l);
  if (!tl) return finish(PlanStatus::Unreachable, 0, "bimanual: left target: " + tl.error());
  auto tr = target_posture(right_ik, p_r);
  if (!tr) return finish(PlanStatus::Unreachable, 0, "bimanual: right target: " + tr.error());
  const Joints4 qdl = *tl, qdr = *tr;
  out.left.q_target = qdl;
  out.right.q_target = qdr;
  auto record = [&](const Joints4& a, double fa, const Joints4& b, double fb) {
    out.left.q.push_back(to_joint_vector(a));
    out.left.hand.push_back(to_task_vector<3>(l.hand(a)));
    out.left.f_e.push_back(fa);
    out.right.q.push_back(to_joint_vector(b));
    out.right.hand.push_back(to_task_vector<3>(r.hand(b)));
    out.right.f_e.push_back(fb);
    out.coupling_error.push_back(std::abs(coupling(l, r, a, b, d, nullptr)));
  };
  detail::Rng rng_l(o.potential.seed), rng_r(o.potential.seed + 1);
  runtime::Sample<4> sl = left_field.sample(ql), sr = right_field.sample(qr);
  record(ql, sl.value, qr, sr.value);
  Vec8 lo8, hi8;
  const Eigen::Vector3d pl = p_l, pr = p_r;
  for (int it = 0;; ++it) {
    if ((ql - qdl).norm() <= o.tol_rad && (qr - qdr).norm() <= o.tol_rad &&
        (l.hand(ql) - pl).norm() <= o.tol_m && (r.hand(qr) - pr).norm() <= o.tol_m) {
      return finish(PlanStatus::Reached, it, {});
    }
    if (it == o.max_iterations) {
      return finish(PlanStatus::MaxIterations, it,
                    "bimanual: " + std::to_string(it) + " steps without reaching both targets");
    }
    Joints4 nl, nr;
    if ((ql - qdl).norm() <= o.potential.step && (qr - qdr).norm() <= o.potential.step) {
      nl = qdl;  // both final steps at once: the targets satisfy the coupling
      nr = qdr;
    } else {
      const Joints4 ul =
          detail::potential_step<4>(ql, qdl, sl.gradient, l.lo, l.hi, o.potential, rng_l);
      const Joints4 ur =
          detail::potential_step<4>(qr, qdr, sr.gradient, r.lo, r.hi, o.potential, rng_r);
      Vec8 du, a, step;
      du << ul - ql, ur - qr;
      const double c = coupling(l, r, ql, qr, d, &a);
      lo8 << l.lo - ql, r.lo - qr;
      hi8 << l.hi - ql, r.hi - qr;
      if (!detail::coupled_step_qp(du, a, c, lo8, hi8, step)) {
        return finish(
            PlanStatus::Infeasible, it,
            "bimanual: no step satisfies the linearised coupling within the joint limits");
      }
      nl = ql + step.head<4>();
      nr = qr + step.tail<4>();
      // Back onto c = 0: minimum-norm Newton corrections, clamped to the limits.
      for (int k = 0; k < kProjections; ++k) {
        Vec8 g;
        const double ck = coupling(l, r, nl, nr, d, &g);
        if (std::abs(ck) < 0.01 * o.eps || !(g.squaredNorm() > 1e-24)) break;
        const Vec8 corr = -g * (ck / g.squaredNorm());
        nl = (nl + corr.head<4>()).cwiseMax(l.lo).cwiseMin(l.hi);
        nr = (nr + corr.tail<4>()).cwiseMax(r.lo).cwiseMin(r.hi);
      }
      if (!(std::abs(coupling(l, r, nl, nr, d, nullptr)) < 0.1 * o.eps)) {
        return finish(PlanStatus::Infeasible, it,
                      "bimanual: the coupling cannot be held at step " + std::to_string(it + 1));
      }
    }
    ql = nl;
    qr = nr;
    sl = left_field.sample(ql);
    sr = right_field.sample(qr);
    record(ql, sl.value, qr, sr.value);
  }
}

}  // namespace csef::planner
