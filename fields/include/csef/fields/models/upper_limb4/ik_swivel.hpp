// Inverse kinematics of the 4-DoF upper limb (docs/conventions.md, upper-limb model) as a swivel
// family with its feasible arcs.
//
// The hand is h = R_s v(q4) with v(q4) = (L2 sin th, 0, -L1 - L2 cos th), th = q4 + pi/2.
// |v|^2 = L1^2 + L2^2 + 2 L1 L2 cos th, so |h| fixes th (and q4) uniquely in [0, pi]. The
// shoulder rotation must map v onto the target direction t/|t|: every such rotation is
// R_s(phi) = Rot(t/|t|, phi) R_0 for one fixed R_0 (v/|v| -> t/|t|) and the swivel angle
// phi in [0, 2 pi), rotating the elbow about the shoulder-hand axis. Each R_s has two
// decompositions R_x(-q1) R_y(-q2) R_z(q3): Euler branch 0 with cos q2 >= 0 and branch 1
// with cos q2 <= 0 (they meet only at the gimbal lock q2 = +-pi/2). Along each branch q is
// continuous in phi, and the shoulder joint limits cut the swivel circle into feasible
// arcs; the arcs are the distinct connected IK solution sets of the target.
//
// The left arm is the sagittal mirror image: its target is mirrored (y negated) and solved
// as the right arm; the joints are the same.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "csef/fields/csef.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"

namespace csef::fields {

/// Radial tolerance (m): a target within this distance of the reachable shell (elbow at a
/// limit) is treated as on it and |t| is clamped, so FK of any returned configuration
/// reaches the target to within this distance plus rounding (~1e-15 m).
inline constexpr double kUpperLimbReachTolerance = 1e-9;
/// Bounds of the swivel sweep and of the number of arcs reported per target.
inline constexpr int kMinSwivelSamples = 16;
inline constexpr int kMaxSwivelSamples = 1024;
inline constexpr int kMaxSwivelArcs = 16;

/// Default joint-space resolution of the sweep (rad), from the convergence check.
inline constexpr double kDefaultSwivelJointStep = 0.15;

/// The fixed swivel angles phi_i = 2 pi i / n of a sweep, with their cos and sin, computed
/// once and shared read-only (by every voxel and thread of a bake), and the joint-space
/// resolution: consecutive samples whose q differ by more than max_joint_step (rad, any
/// shoulder joint) are bisected, because uniform steps in phi are very uneven in q (near
/// the gimbal lock q2 = +-pi/2, q1 and q3 turn fast and narrow arcs hide there).
class SwivelSweep {
 public:
  /// n is clamped to [kMinSwivelSamples, kMaxSwivelSamples], max_joint_step to >= 0.01.
  explicit SwivelSweep(int n, double max_joint_step = kDefaultSwivelJointStep);
  int size() const noexcept { return static_cast<int>(cos_.size()); }
  double max_joint_step() const noexcept { return max_joint_step_; }
  /// phi_i (rad) for any integer i (unwrapped: i may be negative or >= size()).
  double phi(int i) const noexcept;
  double cos(int i) const noexcept { return cos_[static_cast<std::size_t>(i)]; }
  double sin(int i) const noexcept { return sin_[static_cast<std::size_t>(i)]; }

 private:
  std::vector<double> cos_, sin_;
  double max_joint_step_ = kDefaultSwivelJointStep;
};

/// The self-motion family of one hand target: fixed q4 and R_s(phi).
class SwivelFamily {
 public:
  using Joints = UpperLimb4::Joints;

  /// t: the hand target (m) in the shoulder frame of `arm` (left arms mirrored inside).
  SwivelFamily(const UpperLimb4& arm, const Eigen::Vector3d& t,
               double tol = kUpperLimbReachTolerance) noexcept;

  /// False when |t| is outside the shell the elbow limits allow (no configuration at all).
  bool reachable() const noexcept { return reachable_; }
  /// The elbow joint (rad), unique for the target.
  double q4() const noexcept { return q4_; }
  /// |t| minus the clamped radius actually reached (m); |.| <= tol when reachable.
  double radial_error() const noexcept { return radial_error_; }

  /// R_s(phi) of the right-arm problem.
  Eigen::Matrix3d rotation(double phi) const noexcept;
  /// Joints of Euler branch 0 and 1 at the swivel angle with cos c and sin s; each shoulder
  /// angle is the representation (mod 2 pi) within [lower - g, upper + g), g half the
  /// joint's infeasible gap 2 pi - (upper - lower), so q is continuous across the limits.
  /// `approximate` uses an atan2 good to ~1e-5 rad (the sweep's samples only).
  void joints_both(double c, double s, Joints& branch0, Joints& branch1,
                   bool approximate = false) const noexcept;
  /// Joints of one branch at swivel angle phi (rad).
  Joints joints(int branch, double phi) const noexcept;
  /// Signed joint-limit margin (rad): max over the shoulder joints of the circular
  /// distance outside [lower, upper], or minus the distance to the nearest limit inside.
  /// <= 0 exactly when q1..q3 are within their limits. Continuous along the swivel.
  double margin(const Joints& q) const noexcept;
  /// Index (0..2) of the shoulder joint attaining margin(q).
  int binding_joint(const Joints& q) const noexcept;

 private:
  template <bool Approximate>
  void decompose(double c, double s, Joints& q0, Joints& q1) const noexcept;

  Eigen::Matrix3d c_ = Eigen::Matrix3d::Zero();  // t t^T R_0
  Eigen::Matrix3d d_ = Eigen::Matrix3d::Zero();  // R_0 - t t^T R_0
  Eigen::Matrix3d b_ = Eigen::Matrix3d::Zero();  // [t]x R_0
  Eigen::Vector3d lower_, upper_;
  double q4_ = 0.0;
  double radial_error_ = 0.0;
  bool reachable_ = false;
};

/// One feasible arc of one Euler branch, and the ergonomic minimum on it.
struct SwivelArc {
  int branch = 0;            ///< Euler branch 0 (cos q2 >= 0) or 1 (cos q2 <= 0)
  double begin = 0.0;        ///< first feasible swivel angle (rad, unwrapped: read mod 2 pi)
  double end = 0.0;          ///< last feasible swivel angle (rad), >= begin
  bool full_circle = false;  ///< the whole circle is feasible (begin = 0, end = 2 pi)
  double phi = 0.0;          ///< swivel angle of the minimum (rad)
  double value = 0.0;        ///< min of f_e on the arc (0 when no cost was given)
  UpperLimb4::Joints q = UpperLimb4::Joints::Zero();  ///< minimiser on the arc (rad)
  int active_joint = -1;  ///< shoulder joint at its limit at the minimiser (arc end), or -1
};

struct SwivelSolution {
  bool reachable = false;  ///< at least one feasible arc
  double q4 = 0.0;         ///< elbow joint (rad) when the shell is reachable
  int count = 0;           ///< arcs found (branch 0 first; deterministic order)
  bool overflow = false;   ///< more than kMaxSwivelArcs arcs (never seen with paper limits)
  std::array<SwivelArc, kMaxSwivelArcs> arcs{};
};

/// Finds every feasible arc of both branches from the sweep: sign changes of the margin
/// between samples are refined to 1e-12 rad (the arc end kept on the feasible side), and
/// narrow arcs falling between two samples are caught by minimising the margin around
/// each near-feasible local minimum. With `cost`, also minimises f_e on every arc globally:
/// every local minimum of the sampled f_e (and the best sample) is refined by Brent's
/// method on its bracket of neighbouring samples, and both arc ends (joint limit active)
/// are candidates. Deterministic, allocation-free, noexcept.
void solve_swivel(const SwivelFamily& family, const SwivelSweep& sweep, const CsefDefinition* cost,
                  SwivelSolution& out) noexcept;

}  // namespace csef::fields
