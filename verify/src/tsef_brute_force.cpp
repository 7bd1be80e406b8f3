#include "csef/verify/tsef_brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

namespace csef::verify {
namespace {

using Dyn = Eigen::VectorXd;
using DynMat = Eigen::MatrixXd;

struct Kinematics {
  const fields::TsefDefinition* def;
  double min_step = 1e-10;
  Dyn fk(const Dyn& q) const {
    const fields::JointVector j = q;
    return fields::fk(def->model, j);
  }
  DynMat jacobian(const Dyn& q) const {
    const fields::JointVector j = q;
    return fields::jacobian(def->model, j);
  }
  bool within(const Dyn& q) const {
    const fields::ModelInfo& m = def->info();
    for (int i = 0; i < q.size(); ++i)
      if (q[i] < m.lower[i] || q[i] > m.upper[i]) return false;
    return true;
  }
  double fe(const Dyn& q) const {
    const fields::JointVector j = q;
    return fields::evaluate(def->field, j).value;
  }
  // Minimum-norm Newton steps onto FK(q) = t.
  bool project(const Dyn& t, Dyn& q) const {
    for (int it = 0; it < 12; ++it) {
      const Dyn e = t - fk(q);
      if (e.norm() < 1e-12) return true;
      const DynMat j = jacobian(q);
      q += j.transpose() * (j * j.transpose()).ldlt().solve(e);
    }
    return (t - fk(q)).norm() < 1e-11;
  }
  // Descent along the nullspace of J (the self-motion manifold) while f_e decreases.
  double refine(const Dyn& t, Dyn q) const {
    if (!project(t, q) || !within(q)) return INFINITY;
    double f = fe(q);
    if (q.size() == t.size()) return f;  // no redundancy: the projection is the solution
    double step = 0.05;
    while (step > min_step) {
      Eigen::JacobiSVD<DynMat> svd(jacobian(q), Eigen::ComputeFullV);
      const Dyn n = svd.matrixV().col(q.size() - 1);
      bool improved = false;
      for (double dir : {1.0, -1.0}) {
        Dyn c = q + dir * step * n;
        if (project(t, c) && within(c) && fe(c) < f) {
          q = c;
          f = fe(c);
          improved = true;
          break;
        }
      }
      step *= improved ? 1.5 : 0.5;
    }
    return f;
  }
};

// Every posture of the joint grid from the lower limits in steps of `step` (rad) up to the
// upper limits, the last joint fastest, each built by the same repeated additions as nested
// loops would: the generic seed search, for a model of any dof.
template <class Visit>
void for_each_grid_posture(const fields::ModelInfo& m, double step, Visit&& visit) {
  Dyn q = m.lower.head(m.dof);
  for (;;) {
    visit(q);
    int j = m.dof - 1;
    for (; j >= 0; --j) {
      q[j] += step;
      if (q[j] <= m.upper[j]) break;
      q[j] = m.lower[j];
    }
    if (j < 0) return;
  }
}

}  // namespace

double brute_force_tsef(const fields::TsefDefinition& def, const fields::TaskVector& p,
                        const BruteForceOptions& o) {
  const Kinematics k{&def, o.min_step};
  const double step = o.step_rad;
  const Dyn t = (p - def.p0).cast<double>();
  const fields::ModelInfo& m = def.info();
  struct Seed {
    double f;
    Dyn q;
  };
  std::vector<Seed> kept;
  const double near = o.near_m;
  // The upper limb's seeds: its elbow angle is fixed by |t| (law of cosines), so only the
  // three shoulder joints are sampled. Every other model samples its whole joint grid.
  if (const auto* arm = fields::model_as<fields::UpperLimb4>(def.model)) {
    const fields::ArmSegments s = arm->segments();
    const double c = (t.squaredNorm() - s.upper_arm * s.upper_arm - s.forearm * s.forearm) /
                     (2 * s.upper_arm * s.forearm);
    const double q4 = std::acos(std::clamp(c, -1.0, 1.0)) - std::numbers::pi / 2;
    for (double q1 = m.lower[0]; q1 <= m.upper[0]; q1 += step)
      for (double q2 = m.lower[1]; q2 <= m.upper[1]; q2 += step)
        for (double q3 = m.lower[2]; q3 <= m.upper[2]; q3 += step) {
          Dyn q(4);
          q << q1, q2, q3, std::clamp(q4, m.lower[3], m.upper[3]);
          if ((k.fk(q) - t).norm() < near) kept.push_back({k.fe(q), q});
        }
  } else {
    for_each_grid_posture(m, step, [&](const Dyn& q) {
      if ((k.fk(q) - t).norm() < o.planar_near_factor * near) kept.push_back({k.fe(q), q});
    });
  }
  std::sort(kept.begin(), kept.end(), [](const Seed& a, const Seed& b) { return a.f < b.f; });
  // The best seeds by f_e, plus an even spread of the rest (other branches and arcs).
  const auto best_n = static_cast<std::size_t>(o.best_seeds);
  const auto spread_n = static_cast<std::size_t>(o.spread_seeds);
  std::vector<Seed> seeds(kept.begin(), kept.begin() + std::min(best_n, kept.size()));
  for (std::size_t i = best_n; spread_n > 0 && i < kept.size();
       i += std::max<std::size_t>(1, kept.size() / spread_n))
    seeds.push_back(kept[i]);
  double best = INFINITY;
  for (const Seed& s : seeds) best = std::min(best, k.refine(t, s.q));
  return best;
}

}  // namespace csef::verify
