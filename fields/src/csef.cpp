#include "csef/fields/csef.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace csef::fields {
namespace {

// Distance to a centre (Point, and Ball with epsilon): in scaled coordinates the region is
// a Euclidean ball of radius epsilon, so f = r - epsilon with r = ||W (q - c)|| and
// grad f = W^2 (q - c) / r, the paper's eq. (5) (q - q'_min is parallel to q - c).
FieldSample centred(const CsefDefinition& f, const JointVector& q, double epsilon) noexcept {
  FieldSample s;
  const JointVector& c = f.region.center;
  const JointVector d = q - c;
  const double r = (f.weights.cwiseProduct(d)).norm();
  s.gradient = JointVector::Zero(q.size());
  if (r > epsilon) {
    s.value = r - epsilon;
    s.gradient = f.weights.cwiseAbs2().cwiseProduct(d) / r;
    s.closest = c + d * (epsilon / r);
    return s;
  }
  s.closest = q;                   // inside (or on) Omega
  if (!f.signed_inside) return s;  // flat zero inside: gradient 0 is exact
  s.value = r - epsilon;           // minus the distance to the sphere
  if (r > 0.0) {
    s.gradient = f.weights.cwiseAbs2().cwiseProduct(d) / r;
  } else {
    s.status = FieldStatus::GradientUndefined;  // every direction is steepest at the centre
  }
  return s;
}

// Box: the weighted metric is separable, so the closest point is the clamp of q; inside, the
// nearest face is the one with the smallest weighted gap w_i * gap_i.
FieldSample boxed(const CsefDefinition& f, const JointVector& q) noexcept {
  FieldSample s;
  const Region& b = f.region;
  s.closest = q.cwiseMax(b.lower).cwiseMin(b.upper);
  const JointVector d = q - s.closest;
  const double r = f.weights.cwiseProduct(d).norm();
  s.gradient = JointVector::Zero(q.size());
  if (r > 0.0) {
    s.value = r;
    s.gradient = f.weights.cwiseAbs2().cwiseProduct(d) / r;
    return s;
  }
  if (!f.signed_inside) return s;
  double best = std::numeric_limits<double>::infinity();
  int axis = 0;
  double sign = 0.0;
  bool tie = false;
  for (int i = 0; i < q.size(); ++i) {
    const double lo = f.weights[i] * (q[i] - b.lower[i]);
    const double hi = f.weights[i] * (b.upper[i] - q[i]);
    const double gap = std::min(lo, hi);
    if (gap < best) {
      best = gap;
      axis = i;
      sign = lo <= hi ? -1.0 : 1.0;
      tie = (lo == hi);
    } else if (gap == best) {
      tie = true;
    }
  }
  s.value = -best;
  s.gradient[axis] = sign * f.weights[axis];
  if (tie) s.status = FieldStatus::GradientUndefined;
  return s;
}

}  // namespace

FieldSample evaluate(const CsefDefinition& field, const JointVector& q) noexcept {
  if (q.size() != field.dim() || !q.allFinite()) {
    FieldSample s;
    s.gradient = JointVector::Zero(field.dim());
    s.closest = JointVector::Zero(field.dim());
    s.status = FieldStatus::InvalidInput;
    return s;
  }
  FieldSample s;
  switch (field.region.kind) {
    case RegionKind::Point:
      s = centred(field, q, 0.0);
      if (s.value == 0.0) s.status = FieldStatus::GradientUndefined;  // the cone's apex
      return s;
    case RegionKind::Ball:
      return centred(field, q, field.region.epsilon);
    case RegionKind::Box:
      return boxed(field, q);
    case RegionKind::LevelSet:
      break;  // no closed form: baked by the distance transform
  }
  s.gradient = JointVector::Zero(field.dim());
  s.closest = JointVector::Zero(field.dim());
  s.status = FieldStatus::InvalidInput;
  return s;
}

Result<void> validate(const CsefDefinition& field) {
  const int n = field.dim();
  if (n < 1 || n > kMaxDof)
    return make_error("weights: " + std::to_string(n) + " entries, need 1 to 7");
  for (int i = 0; i < n; ++i) {
    if (!(field.weights[i] > 0.0) || !std::isfinite(field.weights[i]))
      return make_error("weights: entry " + std::to_string(i + 1) + " must be positive and finite");
  }
  if (!is_analytic(field.region.kind))
    return make_error(
        "region assessor: no closed-form distance (bake it with baker::bake_level_region)");
  return validate(field.region, n);
}

}  // namespace csef::fields
