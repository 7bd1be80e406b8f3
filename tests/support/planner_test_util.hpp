// Test helpers: a CSEF sampled onto a runtime grid directly from fields::evaluate (values
// and node gradients, cubic Hermite lookups), independent of the baker; the planar arm's
// 2-entry posture and task vectors; a plan's finiteness.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "csef/fields/csef.hpp"
#include "csef/planner/plan.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::test {

template <int D>
runtime::Grid<D> sample_grid(const fields::CsefDefinition& def, const fields::JointVector& lo,
                             const fields::JointVector& hi, int count) {
  std::array<runtime::Axis, D> axes;
  std::size_t n = 1;
  for (int a = 0; a < D; ++a) {
    axes[a] = runtime::Axis{lo[a], hi[a], count};
    n *= static_cast<std::size_t>(count);
  }
  std::vector<float> values(n), grads(n * D);
  fields::JointVector q(D);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t r = i;
    for (int a = D - 1; a >= 0; --a) {
      q[a] = axes[a].node(static_cast<int>(r % static_cast<std::size_t>(count)));
      r /= static_cast<std::size_t>(count);
    }
    const fields::FieldSample s = fields::evaluate(def, q);
    values[i] = static_cast<float>(s.value);
    for (int a = 0; a < D; ++a) grads[i * D + a] = static_cast<float>(s.gradient[a]);
  }
  auto g = runtime::Grid<D>::create(axes, std::move(values), std::move(grads));
  (void)g->set_interpolation(runtime::Interpolation::CubicHermite);
  return std::move(*g);
}

/// A planar-arm posture (rad) and hand point (m).
inline fields::JointVector joints2(double q1, double q2) {
  fields::JointVector q(2);
  q << q1, q2;
  return q;
}
inline fields::TaskVector task2(double x, double y) {
  fields::TaskVector t(2);
  t << x, y;
  return t;
}

/// Every posture, hand point and f_e of the plan is finite.
inline bool all_finite(const planner::Plan& p) {
  for (const auto& q : p.q)
    if (!q.allFinite()) return false;
  for (const auto& h : p.hand)
    if (!h.allFinite()) return false;
  for (double f : p.f_e)
    if (!std::isfinite(f)) return false;
  return true;
}

}  // namespace csef::test
