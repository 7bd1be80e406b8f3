// The brute-force TSEF: an independent reference that knows nothing of elbow branches,
// swivel angles or Euler solutions. A dense joint-space sampling (for the upper limb, q4
// from |p - p0| by the law of cosines and (q1, q2, q3) sampled), the samples near the target
// projected onto FK(q) = p - p0 by minimum-norm Newton steps, then walked along the
// self-motion manifold (the nullspace of J) while f_e decreases within the joint limits.
// Every result is f_e of a feasible configuration, so it bounds F_e from above; `csef verify`
// and the TSEF tests share it. Slow (about 1e5 samples per point): for checks, not bakes.
#pragma once

#include "csef/fields/tsef.hpp"

namespace csef::verify {

struct BruteForceOptions {
  double step_rad = 0.05235987755982988;  ///< joint sampling step (3 degrees)
  double near_m = 0.06;                   ///< samples this close to the target are projected (m)
  double planar_near_factor = 3.0;        ///< without redundancy every near sample is its own seed
  int best_seeds = 30;                    ///< the seeds with the lowest f_e ...
  int spread_seeds = 30;                  ///< ... plus an even spread of the rest (other branches)
  double min_step = 1e-10;                ///< the nullspace walk stops below this step (rad)
};

/// Brute-force F_e at p (m, task frame); +inf when no sample reaches p.
double brute_force_tsef(const fields::TsefDefinition& def, const fields::TaskVector& p,
                        const BruteForceOptions& options = {});

}  // namespace csef::verify
