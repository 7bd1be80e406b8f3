#include "csef/planner/closest_ik.hpp"
#include "csef/fields/numbers.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <boost/math/tools/minima.hpp>

#include "csef/fields/models/planar2/ik_planar2.hpp"

namespace csef::planner {

namespace {
using fields::kTwoPi;

// The representation x + 2 pi k within [lo, hi] closest to ref; NaN when none is inside.
double closest_representation(double x, double lo, double hi, double ref) noexcept {
  double best = std::numeric_limits<double>::quiet_NaN();
  double best_d = std::numeric_limits<double>::infinity();
  // Shift x near ref first, then try the neighbours (limits span at most a few turns).
  const double base = x + kTwoPi * std::round((ref - x) / kTwoPi);
  for (int k = -2; k <= 2; ++k) {
    const double c = base + kTwoPi * k;
    if (c < lo - 1e-12 || c > hi + 1e-12) continue;
    const double d = std::abs(c - ref);
    if (d < best_d) best_d = d, best = std::clamp(c, lo, hi);
  }
  return best;
}
}  // namespace

IkChoice<2> closest_ik(const fields::PlanarArm2& arm, const Eigen::Vector2d& t,
                       const Eigen::Vector2d& q_prev) noexcept {
  IkChoice<2> out;
  if (!t.allFinite() || !q_prev.allFinite()) return out;
  const fields::Planar2Branches ik = fields::ik_planar2(arm, t);
  const fields::JointVector& lo = arm.info().lower;
  const fields::JointVector& hi = arm.info().upper;
  double best = std::numeric_limits<double>::infinity();
  for (int b = 0; b < ik.count; ++b) {
    Eigen::Vector2d q;
    bool ok = true;
    for (int j = 0; j < 2; ++j) {
      q[j] = closest_representation(ik.q[b][j], lo[j], hi[j], q_prev[j]);
      ok = ok && std::isfinite(q[j]);
    }
    if (!ok) continue;
    const double d = (q - q_prev).squaredNorm();
    if (d < best) best = d, out.found = true, out.q = q, out.branch = ik.id[b];
  }
  return out;
}

IkChoice<4> closest_ik(const fields::UpperLimb4& arm, const fields::SwivelSweep& sweep,
                       const Eigen::Vector3d& t, const Eigen::Vector4d& q_prev) noexcept {
  IkChoice<4> out;
  if (!t.allFinite() || !q_prev.allFinite()) return out;
  const fields::SwivelFamily family(arm, t);
  if (!family.reachable()) return out;
  const int n = sweep.size();
  // Squared distance on a branch; where the shoulder leaves its limits a finite penalty
  // far above any squared distance (< 4 (2 pi)^2), growing with the violation, so that
  // Brent's parabolic steps stay finite and lead back inside.
  constexpr double kInfeasible = 1e6;
  auto cost = [&](int branch, double phi) {
    const fields::SwivelFamily::Joints q = family.joints(branch, phi);
    const double m = family.margin(q);
    if (m > 0.0) return kInfeasible * (1.0 + m);
    return (q - q_prev).squaredNorm();
  };
  double best = kInfeasible;
  int best_branch = -1, best_i = 0;
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < n; ++i) {
      const double c = cost(b, sweep.phi(i));
      if (c < best) best = c, best_branch = b, best_i = i;
    }
  if (best_branch < 0) return out;
  // Brent on the bracket of the neighbouring samples; the refined point is kept only when
  // it beats the sample, so it is feasible too.
  double phi = sweep.phi(best_i);
  const auto r =
      boost::math::tools::brent_find_minima([&](double x) { return cost(best_branch, x); },
                                            sweep.phi(best_i - 1), sweep.phi(best_i + 1), 40);
  if (r.second < best) phi = r.first;
  out.found = true;
  out.q = family.joints(best_branch, phi);
  out.branch = best_branch;
  return out;
}

}  // namespace csef::planner

namespace csef::planner {
int ClosestIk<fields::UpperLimb4>::branch_of(const Eigen::Vector4d& q) noexcept {
  return std::cos(q[1]) >= 0.0 ? 0 : 1;
}
}  // namespace csef::planner
