#include "csef/fields/rula_angles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "csef/fields/anthropometry.hpp"

namespace csef::fields {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// The deltoid's lateral extent beyond the joint centre, of body height (a project choice,
// rula_options.hpp).
constexpr double kSideFraction = 0.05;

using Row = Eigen::Matrix<double, 1, 4>;

}  // namespace

Result<RulaAngles> rula_angles(const UpperLimb4& model, const UpperLimb4::Joints& q,
                               const RulaOptions& options, RulaAnglesJacobian* jacobian) {
  if (!q.allFinite()) return make_error("rula_angles: q has a non-finite entry");
  if (auto v = validate(options); !v) return make_error(v.error());

  // The height a model's L1 implies by Winter's upper-arm fraction.
  const double height = model.segments().upper_arm / anthropometry::kUpperArm.length;
  RulaAngles a;
  a.midline_m = options.shoulder_half_width_m > 0.0 ? options.shoulder_half_width_m
                                                    : anthropometry::kHalfShoulderWidth * height;
  a.side_threshold_m =
      options.side_threshold_m >= 0.0 ? options.side_threshold_m : kSideFraction * height;
  a.reach_m = model.segments().upper_arm + model.segments().forearm;

  // Upper-arm direction u = R_s (0, 0, -1) in forward / outward / downward components.
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double uf = s2, ul = s1 * c2, ud = c1 * c2;
  const Row duf(0.0, c2, 0.0, 0.0);
  const Row dul(c1 * c2, -s1 * s2, 0.0, 0.0);
  const Row dud(-s1 * c2, -c1 * s2, 0.0, 0.0);

  // Elevation of the forward/frontal part: atan2(rho, u_d), rho = |(max(u_f, 0), u_l)|.
  const double m = std::max(uf, 0.0);
  const Row dm = uf > 0.0 ? duf : Row::Zero();
  const double rho = std::hypot(m, ul);
  a.elevation_deg = kDeg * std::atan2(rho, ud);
  Row d_elev = Row::Zero();
  if (rho > 0.0) {
    const Row drho = (m * dm + ul * dul) / rho;
    d_elev = kDeg * (ud * drho - rho * dud) / (rho * rho + ud * ud);
  }  // else: the cone's apex (hanging straight down); the band function is flat there

  // Extension: the angle behind the frontal plane.
  Row d_ext = Row::Zero();
  if (uf < 0.0) {
    const double b = std::min(-uf, 1.0);
    a.extension_deg = kDeg * std::asin(b);
    const double cb = std::sqrt(1.0 - b * b);
    if (cb > 0.0) d_ext = -kDeg * duf / cb;
  }

  // Abduction: the angle out of the sagittal plane (|u| = 1, so u_l^2 + n^2 = 1).
  const double n = std::hypot(uf, ud);
  a.abduction_deg = kDeg * std::atan2(ul, n);
  Row d_abd = Row::Zero();
  if (n > 0.0) {
    const Row dn = (uf * duf + ud * dud) / n;
    d_abd = kDeg * (n * dul - ul * dn) / (ul * ul + n * n);
  }  // else: pointing straight sideways, deep in the flat "abducted" band

  a.elbow_flexion_deg = kDeg * q[3] + 90.0;

  // Hand: outward is -y for the right arm and +y for the (mirrored) left arm.
  const double out = model.side() == Side::Right ? -1.0 : 1.0;
  a.hand_lateral_m = out * model.fk(q).y();

  if (jacobian != nullptr) {
    jacobian->row(0) = d_elev;
    jacobian->row(1) = d_ext;
    jacobian->row(2) = d_abd;
    jacobian->row(3) = Row(0.0, 0.0, 0.0, kDeg);
    jacobian->row(4) = out * model.jacobian(q).row(1);
  }
  return a;
}

}  // namespace csef::fields
