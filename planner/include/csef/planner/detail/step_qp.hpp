// Internal, exposed for tests: the bimanual planner's per-step QP (docs/planner.md),
//   min |d - du|^2  s.t.  c + a . d = 0,  lo <= d <= hi,
// over the 8 joints of two 4-DoF arms (rad).
#pragma once

#include <Eigen/Core>

namespace csef::planner::detail {

using Vec8 = Eigen::Matrix<double, 8, 1>;

/// The exact KKT solution d = du - a (a . du + c) / |a|^2 when it respects the bounds (then
/// it is the bounded QP's optimum too), else NLopt SLSQP on the bounded QP. False when
/// |a| = 0 or no feasible step is found (|c + a . d| >= 1e-9).
bool coupled_step_qp(const Vec8& du, const Vec8& a, double c, const Vec8& lo, const Vec8& hi,
                     Vec8& d);

}  // namespace csef::planner::detail
