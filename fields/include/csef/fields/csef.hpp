// The Configuration Space Ergonomic Field (paper eqs. (1)-(5)):
//   f_e(q) = min over q' in Omega of ||W (q - q')||,
//   grad f_e(q) = W^2 (q - q'_min) / ||W (q - q'_min)||.
// Unsigned mode: zero inside Omega. Signed mode: minus the weighted distance to the
// boundary inside Omega, so the gradient stays informative there (it points outward).
#pragma once


#include "csef/fields/joint_vector.hpp"
#include "csef/fields/region.hpp"
#include "csef/runtime/result.hpp"

namespace csef::fields {

struct CsefDefinition {
  Region region;
  JointVector weights;         ///< w_i > 0, dimensionless
  bool signed_inside = false;  ///< signed distance inside Omega

  int dim() const noexcept { return static_cast<int>(weights.size()); }
};

enum class FieldStatus {
  Ok = 0,
  GradientUndefined = 1,  ///< on a ridge (q = q_opt, the ball centre, a box medial point):
                          ///< value exact, gradient set to zero (or one of the one-sided ones)
  InvalidInput = 2,       ///< non-finite q or wrong dimension: value 0, gradient 0
};

struct FieldSample {
  double value = 0.0;    ///< f_e(q), weighted rad
  JointVector gradient;  ///< grad f_e(q), weighted rad per rad
  JointVector closest;   ///< q'_min, the closest point of Omega (rad); q itself inside Omega
  FieldStatus status = FieldStatus::Ok;
};

/// Evaluates f_e and its gradient at q (rad). Never throws, never allocates. A level-set
/// region (no closed form) answers InvalidInput.
FieldSample evaluate(const CsefDefinition& field, const JointVector& q) noexcept;

/// Checks a definition: matching dimensions (1..7), positive finite weights, an analytic
/// region (point, ball, box) valid by validate(Region, dim). The error is one line naming
/// the fault.
Result<void> validate(const CsefDefinition& field);

}  // namespace csef::fields
