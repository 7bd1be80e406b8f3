// The Cartesian impedance law (docs/robot.md, "The law"). Everything in update() is
// fixed-size Eigen (LDLT<7x7>, SelfAdjointEigenSolver<6x6>): no heap, no exceptions.
#include "csef/robot/cartesian_impedance.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace csef::robot {
namespace {

bool finite_positive(double v) noexcept { return std::isfinite(v) && v > 0.0; }
bool finite_non_negative(double v) noexcept { return std::isfinite(v) && v >= 0.0; }

bool finite_state(const PandaState& s) noexcept {
  return s.q.allFinite() && s.dq.allFinite() && s.O_T_EE.matrix().allFinite() &&
         s.zero_jacobian.allFinite() && s.coriolis.allFinite() &&
         (!s.has_mass || s.mass.allFinite());
}

}  // namespace

Vector7d CartesianImpedanceController::safe_torque(const Vector7d& dq) const noexcept {
  const Vector7d tau = -options_.safe_joint_damping * dq;
  return tau.allFinite() ? tau : Vector7d::Zero();
}

namespace {

Vector6d stiffness_diagonal(double kt, double kr) noexcept {
  Vector6d k;
  k << kt, kt, kt, kr, kr, kr;
  return k;
}

}  // namespace

Result<CartesianImpedanceController> CartesianImpedanceController::create(
    const ImpedanceOptions& o) {
  const char* bad = nullptr;
  if (!finite_positive(o.translational_stiffness)) {
    bad = "translational_stiffness must be finite and > 0 (N/m)";
  } else if (!finite_positive(o.rotational_stiffness)) {
    bad = "rotational_stiffness must be finite and > 0 (Nm/rad)";
  } else if (!finite_positive(o.damping_ratio)) {
    bad = "damping_ratio must be finite and > 0";
  } else if (!finite_non_negative(o.nullspace_stiffness)) {
    bad = "nullspace_stiffness must be finite and >= 0 (Nm/rad)";
  } else if (!o.rest_posture.allFinite()) {
    bad = "rest_posture must be finite (rad)";
  } else if (!(o.filter > 0.0 && o.filter <= 1.0)) {
    bad = "filter must be in (0, 1] (per tick)";
  } else if (!finite_non_negative(o.ramp_time)) {
    bad = "ramp_time must be finite and >= 0 (s)";
  } else if (!finite_positive(o.period)) {
    bad = "period must be finite and > 0 (s)";
  } else if (!finite_positive(o.max_torque_rate)) {
    bad = "max_torque_rate must be finite and > 0 (Nm/s)";
  } else if (!o.max_torque.allFinite() || (o.max_torque.array() <= 0.0).any()) {
    bad = "max_torque must be finite and > 0 on every joint (Nm)";
  } else if (!finite_positive(o.inertia_eigenvalue_floor)) {
    bad = "inertia_eigenvalue_floor must be finite and > 0";
  } else if (!finite_positive(o.pseudoinverse_damping)) {
    bad = "pseudoinverse_damping must be finite and > 0";
  } else if (!finite_non_negative(o.safe_joint_damping)) {
    bad = "safe_joint_damping must be finite and >= 0 (Nm s/rad)";
  } else if (o.damping != DampingDesign::TaskInertia && o.damping != DampingDesign::UnitMass) {
    bad = "damping must be task_inertia or unit_mass";
  }
  if (bad != nullptr) return make_error(std::string("impedance controller: ") + bad);
  return CartesianImpedanceController(o);
}

CartesianImpedanceController::CartesianImpedanceController(const ImpedanceOptions& o) noexcept
    : options_(o),
      k_cmd_(stiffness_diagonal(o.translational_stiffness, o.rotational_stiffness)),
      k_(k_cmd_),
      zeta_cmd_(o.damping_ratio),
      zeta_(o.damping_ratio),
      k_ns_cmd_(o.nullspace_stiffness),
      k_ns_(o.nullspace_stiffness),
      q_rest_(o.rest_posture) {}

void CartesianImpedanceController::start(const PandaState& state) noexcept {
  if (!state.q.allFinite() || !state.O_T_EE.matrix().allFinite()) {
    started_ = false;
    return;
  }
  target_cmd_ = CartesianPose::from_transform(state.O_T_EE);
  target_ = target_cmd_;
  target_prev_ = target_cmd_;
  k_ = k_cmd_;
  zeta_ = zeta_cmd_;
  k_ns_ = k_ns_cmd_;
  if (options_.rest_from_start) q_rest_ = state.q;
  tau_prev_.setZero();
  ticks_ = 0;
  started_ = true;
}

bool CartesianImpedanceController::set_target(const CartesianPose& target) noexcept {
  if (!target.finite()) return false;
  target_cmd_.position = target.position;
  target_cmd_.orientation = target.orientation.normalized();
  return true;
}

bool CartesianImpedanceController::set_stiffness(double translational, double rotational) noexcept {
  if (!finite_positive(translational) || !finite_positive(rotational)) return false;
  k_cmd_ = stiffness_diagonal(translational, rotational);
  return true;
}

bool CartesianImpedanceController::set_damping_ratio(double zeta) noexcept {
  if (!finite_positive(zeta)) return false;
  zeta_cmd_ = zeta;
  return true;
}

bool CartesianImpedanceController::set_nullspace(double stiffness,
                                                 const Vector7d& rest_posture) noexcept {
  if (!finite_non_negative(stiffness) || !rest_posture.allFinite()) return false;
  k_ns_cmd_ = stiffness;
  q_rest_ = rest_posture;
  return true;
}

ControlOutput CartesianImpedanceController::finish(const Vector7d& tau,
                                                   ControlOutput out) noexcept {
  // The rate limit first, then the clamp: a clamped torque moves toward zero, so both bounds
  // hold at once as long as the previous torque was within the clamp (it always is).
  const double step = options_.max_torque_rate * options_.period;
  const Vector7d delta = tau - tau_prev_;
  const Vector7d limited = delta.cwiseMax(-step).cwiseMin(step);
  out.rate_limited = (limited.array() != delta.array()).any();
  const Vector7d raw = tau_prev_ + limited;
  const Vector7d clamped = raw.cwiseMax(-options_.max_torque).cwiseMin(options_.max_torque);
  out.clamped = (clamped.array() != raw.array()).any();
  tau_prev_ = clamped;
  out.tau = clamped;
  return out;
}

ControlOutput CartesianImpedanceController::update(const PandaState& s) noexcept {
  ControlOutput out;
  if (!started_) {
    out.status = ControlStatus::NotStarted;
    return out;
  }
  if (!finite_state(s)) {
    // Safe answer: joint damping only (no pose, Jacobian or model is trusted), or nothing when
    // the velocity itself is bad; still rate-limited so the torque does not jump.
    out = finish(safe_torque(s.dq), out);
    out.status = ControlStatus::NonFiniteInput;
    return out;
  }

  // Filters toward the commands: first order, slerp for the orientation.
  const double a = options_.filter;
  target_prev_ = target_;
  target_.position += a * (target_cmd_.position - target_.position);
  target_.orientation = target_.orientation.slerp(a, target_cmd_.orientation).normalized();
  k_ += a * (k_cmd_ - k_);
  zeta_ += a * (zeta_cmd_ - zeta_);
  k_ns_ += a * (k_ns_cmd_ - k_ns_);

  ++ticks_;
  const double ramp =
      options_.ramp_time > 0.0
          ? std::min(1.0, static_cast<double>(ticks_) * options_.period / options_.ramp_time)
          : 1.0;
  const Vector6d k = ramp * k_;

  // Pose error e = x_d - x in the base frame (Franka's quaternion error, sign reversed).
  const Eigen::Matrix3d R = s.O_T_EE.linear();
  Eigen::Quaterniond qc(R);
  qc.normalize();
  if (target_.orientation.coeffs().dot(qc.coeffs()) < 0.0) qc.coeffs() = -qc.coeffs();
  const Eigen::Quaterniond q_err = qc.inverse() * target_.orientation;
  Vector6d e;
  e.head<3>() = target_.position - s.O_T_EE.translation();
  e.tail<3>() = R * q_err.vec();

  const Jacobian& J = s.zero_jacobian;
  Vector6d e_dot = -J * s.dq;
  if (options_.target_velocity_feedforward) {
    e_dot.head<3>() += (target_.position - target_prev_.position) / options_.period;
    Eigen::Quaterniond dq_d = target_.orientation * target_prev_.orientation.inverse();
    if (dq_d.w() < 0.0) dq_d.coeffs() = -dq_d.coeffs();
    e_dot.tail<3>() += 2.0 * dq_d.vec() / options_.period;  // small-angle angular velocity
  }

  // Task-space inertia Lambda = (J M^-1 J^T)^-1 through the eigen decomposition of the
  // well-defined A = J M^-1 J^T; eigenvalues below the floor are raised to it so that Lambda
  // stays bounded near singularities (docs/robot.md, "Damping and nullspace").
  bool have_lambda = false;
  Matrix6d lambda_half, lambda;
  Eigen::Matrix<double, 7, 6> minv_jt;
  if (s.has_mass) {
    const Eigen::LDLT<Matrix7d> ldlt(s.mass);
    if (ldlt.info() == Eigen::Success && ldlt.isPositive() &&
        (ldlt.vectorD().array() > 0.0).all()) {
      minv_jt = ldlt.solve(J.transpose());
      Matrix6d A = J * minv_jt;
      A = 0.5 * (A + A.transpose()).eval();
      const Eigen::SelfAdjointEigenSolver<Matrix6d> es(A);
      if (es.info() == Eigen::Success && minv_jt.allFinite()) {
        const Vector6d ev = es.eigenvalues().cwiseMax(options_.inertia_eigenvalue_floor);
        const Matrix6d& V = es.eigenvectors();
        lambda = V * ev.cwiseInverse().asDiagonal() * V.transpose();
        lambda_half = V * ev.cwiseSqrt().cwiseInverse().asDiagonal() * V.transpose();
        have_lambda = true;
      }
    }
  }

  Matrix6d D;
  const Vector6d k_sqrt = k.cwiseSqrt();
  if (have_lambda && options_.damping == DampingDesign::TaskInertia) {
    // Factorisation design: D = zeta (Lambda^1/2 K^1/2 + K^1/2 Lambda^1/2).
    D = zeta_ * (lambda_half * k_sqrt.asDiagonal() + k_sqrt.asDiagonal() * lambda_half);
  } else {
    D = (2.0 * zeta_ * k_sqrt).asDiagonal();
  }
  const Vector6d F = k.cwiseProduct(e) + D * e_dot;

  // Nullspace: N^T = I - J^T J_bar^T, J_bar = M^-1 J^T Lambda (dynamically consistent), else
  // I - J^T (J J^T + lambda^2 I)^-1 J (franka_ros's damped pseudoinverse).
  Matrix7d NT;
  if (have_lambda) {
    NT = Matrix7d::Identity() - J.transpose() * lambda * minv_jt.transpose();
  } else {
    const double l2 = options_.pseudoinverse_damping * options_.pseudoinverse_damping;
    const Matrix6d JJt = J * J.transpose() + l2 * Matrix6d::Identity();
    const Eigen::LDLT<Matrix6d> ldlt(JJt);
    NT = Matrix7d::Identity() - J.transpose() * ldlt.solve(J);
  }
  const Vector7d tau0 = k_ns_ * (q_rest_ - s.q) - 2.0 * std::sqrt(k_ns_) * s.dq;

  Vector7d tau = J.transpose() * F + NT * tau0 + s.coriolis;
  out.error = e;
  out.wrench = F;
  out.ramp = ramp;
  out.task_inertia = have_lambda;
  if (!tau.allFinite()) {
    // Overflow in a finite but absurd state: answer like a non-finite input.
    out = finish(safe_torque(s.dq), out);
    out.status = ControlStatus::NonFiniteInput;
    return out;
  }
  out = finish(tau, out);
  out.status = (out.rate_limited || out.clamped) ? ControlStatus::Saturated
               : ramp < 1.0                      ? ControlStatus::Ramping
                                                 : ControlStatus::Ok;
  return out;
}

}  // namespace csef::robot
