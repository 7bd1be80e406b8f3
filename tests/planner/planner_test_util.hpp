// Test helpers: a CSEF sampled onto a runtime grid directly from fields::evaluate (values
// and node gradients, cubic Hermite lookups), independent of the baker.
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
