#pragma once
// Sampling a planned human joint trajectory at the simulation's clock: shared by the
// unimanual trial and the co-carrying trial, which read their plans the same way.
#include <cstddef>
#include <vector>

#include "csef/sim/trial.hpp"

namespace csef::sim::detail {

/// The planned posture at plan time t (s): linear between the plan's time stamps, held
/// before the first and after the last. `k` is the caller's cursor (t never decreases).
inline Vector4 plan_at(const std::vector<Vector4>& q, const std::vector<double>& time, double t,
                       std::size_t& k) {
  if (t <= time.front()) return q.front();
  if (t >= time.back()) return q.back();
  while (k + 1 < time.size() && time[k + 1] < t) ++k;
  const double span = time[k + 1] - time[k];
  const double s = span > 0.0 ? (t - time[k]) / span : 1.0;
  return (1.0 - s) * q[k] + s * q[k + 1];
}

}  // namespace csef::sim::detail
