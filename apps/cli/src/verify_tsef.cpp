#include "csef/cli/verify_tsef.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Dense>

#include "csef/cli/field_metadata.hpp"
#include "csef/fields/planar_arm.hpp"
#include "csef/fields/upper_limb.hpp"

namespace csef::cli {
namespace {

using Dyn = Eigen::VectorXd;
using DynMat = Eigen::MatrixXd;

struct Kinematics {
  const fields::TsefDefinition* def;
  Dyn fk(const Dyn& q) const {
    if (const auto* a = std::get_if<fields::PlanarArm2>(&def->model)) return a->fk(q.head<2>());
    return std::get<fields::UpperLimb4>(def->model).fk(q.head<4>());
  }
  DynMat jacobian(const Dyn& q) const {
    if (const auto* a = std::get_if<fields::PlanarArm2>(&def->model)) return a->jacobian(q.head<2>());
    return std::get<fields::UpperLimb4>(def->model).jacobian(q.head<4>());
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
    while (step > 1e-10) {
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

}  // namespace

Result<fields::TsefDefinition> tsef_definition_from_file(const formats::FieldFile& file) {
  Result<std::string> model = string_attribute(file, "model");
  if (!model) return make_error(model.error());
  Result<std::vector<double>> lo = numbers_attribute(file, "joint_lower");
  Result<std::vector<double>> hi = numbers_attribute(file, "joint_upper");
  Result<std::vector<double>> p0 = numbers_attribute(file, "p0");
  Result<std::vector<double>> penalty = numbers_attribute(file, "penalty");
  for (const auto* e : {&lo.error(), &hi.error(), &p0.error(), &penalty.error()})
    if (!e->empty()) return make_error(*e);
  fields::TsefDefinition def;
  if (model.value() == "planar2") {
    Result<std::vector<double>> l = numbers_attribute(file, "link_lengths_m");
    if (!l) return make_error(l.error());
    if (l->size() != 2) return make_error("attribute 'link_lengths_m' needs 2 entries");
    def.model = fields::PlanarArm2((*l)[0], (*l)[1]);
  } else if (model.value() == "upper_limb4") {
    Result<std::vector<double>> l1 = numbers_attribute(file, "upper_arm_length_m");
    Result<std::vector<double>> l2 = numbers_attribute(file, "forearm_length_m");
    Result<std::string> side = string_attribute(file, "arm");
    for (const auto* e : {&l1.error(), &l2.error(), &side.error()})
      if (!e->empty()) return make_error(*e);
    if (lo->size() != 4 || hi->size() != 4) return make_error("joint limits need 4 entries");
    fields::UpperLimb4 arm({l1->front(), l2->front()},
                           side.value() == "left" ? fields::Side::Left : fields::Side::Right);
    arm.set_limits(Eigen::Map<const Eigen::Vector4d>(lo->data()),
                   Eigen::Map<const Eigen::Vector4d>(hi->data()));
    def.model = arm;
  } else {
    return make_error("attribute 'model' = '" + model.value() + "' is not planar2 or upper_limb4");
  }
  Result<fields::CsefDefinition> csef = csef_from_file(file, def.dof());
  if (!csef) return make_error(csef.error());
  def.field = csef.value();
  def.p0 = fields::TaskVector(static_cast<Eigen::Index>(p0->size()));
  for (std::size_t i = 0; i < p0->size(); ++i) def.p0[static_cast<Eigen::Index>(i)] = (*p0)[i];
  def.penalty = penalty->front();
  if (std::string bad = fields::validate(def); !bad.empty()) return make_error(bad);
  return def;
}

double brute_force_tsef(const fields::TsefDefinition& def, const fields::TaskVector& p,
                        double step) {
  const Kinematics k{&def};
  const Dyn t = (p - def.p0).cast<double>();
  const fields::ModelInfo& m = def.info();
  struct Seed {
    double f;
    Dyn q;
  };
  std::vector<Seed> kept;
  const double near = 0.06;  // m: samples this close to the target are projected onto it
  if (const auto* arm = std::get_if<fields::UpperLimb4>(&def.model)) {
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
    for (double q1 = m.lower[0]; q1 <= m.upper[0]; q1 += step)
      for (double q2 = m.lower[1]; q2 <= m.upper[1]; q2 += step) {
        Dyn q(2);
        q << q1, q2;
        if ((k.fk(q) - t).norm() < 3 * near) kept.push_back({k.fe(q), q});
      }
  }
  std::sort(kept.begin(), kept.end(), [](const Seed& a, const Seed& b) { return a.f < b.f; });
  // The best seeds by f_e, plus an even spread of the rest (other branches and arcs).
  std::vector<Seed> seeds(kept.begin(), kept.begin() + std::min<std::size_t>(30, kept.size()));
  for (std::size_t i = 30; i < kept.size(); i += std::max<std::size_t>(1, kept.size() / 30))
    seeds.push_back(kept[i]);
  double best = INFINITY;
  for (const Seed& s : seeds) best = std::min(best, k.refine(t, s.q));
  return best;
}

Result<TsefVerifyReport> verify_tsef(const formats::FieldFile& file, const TsefVerifyOptions& o) {
  Result<fields::TsefDefinition> def = tsef_definition_from_file(file);
  if (!def) return make_error(def.error());
  const formats::Layer* reach = file.find_layer("reachable");
  const formats::Layer* q_star = file.find_layer("q_star");
  if (!reach || !q_star) return make_error("a tsef file needs the layers 'reachable' and 'q_star'");
  std::vector<std::uint64_t> reachable;
  for (std::uint64_t i = 0; i < reach->data.size(); ++i)
    if (reach->data[i] != 0.0f) reachable.push_back(i);
  if (reachable.empty()) return make_error("no reachable voxel");
  const Kinematics k{&def.value()};
  const int dim = static_cast<int>(file.axes.size()), dof = def->dof();
  std::vector<std::uint64_t> stride(static_cast<std::size_t>(dim), 1);
  for (int a = dim - 2; a >= 0; --a) stride[a] = stride[a + 1] * static_cast<std::uint64_t>(file.axes[a + 1].axis.count);
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<std::size_t> pick(0, reachable.size() - 1);
  TsefVerifyReport r;
  const double step = o.step_deg * std::numbers::pi / 180.0;
  for (std::uint64_t s = 0; s < o.voxels; ++s) {
    const std::uint64_t i = reachable[pick(rng)];
    fields::TaskVector p(dim);
    for (int a = 0; a < dim; ++a)
      p[a] = file.axes[a].axis.node(static_cast<int>((i / stride[a]) % static_cast<std::uint64_t>(file.axes[a].axis.count)));
    Dyn q(dof);
    for (int j = 0; j < dof; ++j) q[j] = q_star->data[i * static_cast<std::uint64_t>(dof) + j];
    r.max_fk_error = std::max(r.max_fk_error, (k.fk(q) - (p - def->p0).cast<double>()).norm());
    for (int j = 0; j < dof; ++j)
      r.max_limit_excess = std::max({r.max_limit_excess, def->info().lower[j] - q[j], q[j] - def->info().upper[j]});
    r.max_qstar_mismatch =
        std::max(r.max_qstar_mismatch, std::abs(k.fe(q) - static_cast<double>(file.value.data[i])));
    const double brute = brute_force_tsef(def.value(), p, step);
    ++r.voxels;
    if (!std::isfinite(brute)) {
      ++r.brute_missed;
      continue;
    }
    const double baked = file.value.data[i];
    r.max_above = std::max(r.max_above, baked - brute);
    r.max_below = std::max(r.max_below, brute - baked);
  }
  // q* is stored as float32: 2^-24 relative on each angle moves the hand by ~1e-7 m.
  // Global: never above the brute force. Feasible: the value is f_e of a stored q* that
  // reaches p within the limits, so being below the brute force only means it stalled.
  r.passed = r.max_above <= o.tolerance && r.max_qstar_mismatch <= o.tolerance && r.max_fk_error < 1e-5 &&
             r.max_limit_excess <= 1e-6 && r.brute_missed * 10 <= r.voxels;
  return r;
}

}  // namespace csef::cli
