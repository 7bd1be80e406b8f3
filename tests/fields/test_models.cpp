// The shared property suite of the kinematic models, written once and instantiated for every
// model in fields::ArmModel (so a newly registered model runs it without a new line here):
// registry and limits, the analytic Jacobian against central finite differences of FK, the
// FK/IK round trip through the model's own TSEF branches, the left/right sagittal mirror,
// and the parameters a file records rebuilding the same model.
#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "csef/fields/model_registry.hpp"
#include "csef/fields/tsef.hpp"

using namespace csef::fields;
using csef::Result;
namespace {

// A subject that differs from every default: 1.6 m, measured forearm, limits shrunk by 0.1 rad.
template <class M>
Subject odd_subject(Side side) {
  Subject s;
  s.height = 1.6;
  s.forearm = 0.31;
  s.side = side;
  const M model;
  const ModelInfo& info = model.info();
  s.lower = (info.lower.array() + 0.1).matrix();
  s.upper = (info.upper.array() - 0.1).matrix();
  return s;
}

template <class M>
typename M::Joints random_joints(const M& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  typename M::Joints q;
  for (int i = 0; i < M::kDof; ++i)
    q[i] = m.info().lower[i] + u(rng) * (m.info().upper[i] - m.info().lower[i]);
  return q;
}

template <class M>
M built(const Subject& s) {
  Result<M> m = M::from_subject(s);
  REQUIRE(m.ok());
  return m.value();
}

// The default model and one built for an unusual left-handed subject.
template <class M>
std::vector<M> two_models() {
  std::vector<M> models;
  models.push_back(M());
  models.push_back(built<M>(odd_subject<M>(Side::Left)));
  return models;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("model: registry entry, joints and limits", "[models]", ArmModel) {
  using M = TestType;
  const ModelEntry* e = find_model(M::kName);
  REQUIRE(e != nullptr);
  CHECK(e->dof == M::kDof);
  CHECK(e->task_dim == M::kTaskDim);
  CHECK(e->has_sides == M::kHasSides);
  CHECK(model_names().find(std::string(M::kName)) != std::string::npos);
  const M m;
  CHECK(model_entry(ArmModel(m)).name == M::kName);
  const ModelInfo& info = m.info();
  CHECK(info.name == M::kName);
  CHECK(info.dof == M::kDof);
  CHECK(info.task_dim == M::kTaskDim);
  REQUIRE(info.joint_names.size() == static_cast<std::size_t>(M::kDof));
  REQUIRE(info.joint_long_names.size() == static_cast<std::size_t>(M::kDof));
  REQUIRE(info.lower.size() == M::kDof);
  REQUIRE(info.upper.size() == M::kDof);
  for (int i = 0; i < M::kDof; ++i) {
    CHECK(std::isfinite(info.lower[i]));
    CHECK(info.lower[i] < info.upper[i]);
  }
  CHECK(m.validate().ok());
  CHECK(e->paper_csef().dim() == M::kDof);
  // A subject's limits replace the model's, and bad ones are refused naming the joint.
  const Subject s = odd_subject<M>(Side::Right);
  CHECK(built<M>(s).info().lower == *s.lower);
  Subject inverted = s;
  std::swap(inverted.lower, inverted.upper);
  CHECK(M::from_subject(inverted).error() == "subject joint limits: joint 1 needs lower < upper");
  Subject short_limits = s;
  short_limits.lower = JointVector::Zero(M::kDof - 1 > 0 ? M::kDof - 1 : 2);
  CHECK(!M::from_subject(short_limits).ok());
}

TEMPLATE_LIST_TEST_CASE("model: analytic Jacobian = central differences of FK", "[models]",
                        ArmModel) {
  using M = TestType;
  std::mt19937_64 rng(11);
  for (const M& m : two_models<M>()) {
    for (int k = 0; k < 200; ++k) {
      const typename M::Joints q = random_joints(m, rng);
      typename M::Jacobian fd;
      const double h = 1e-6;
      for (int i = 0; i < M::kDof; ++i) {
        typename M::Joints e = M::Joints::Zero();
        e[i] = h;
        fd.col(i) = (m.fk(q + e) - m.fk(q - e)) / (2 * h);
      }
      // Central differences of a ~1 m FK: truncation ~h^2, rounding ~1e-16 / h = 1e-10.
      REQUIRE((m.jacobian(q) - fd).cwiseAbs().maxCoeff() < 1e-8);
      // The ArmModel face returns the same numbers.
      const JointVector qv = q;
      REQUIRE((jacobian(ArmModel(m), qv) - TaskJacobian(m.jacobian(q))).norm() == 0.0);
      REQUIRE((fk(ArmModel(m), qv) - TaskVector(m.fk(q))).norm() == 0.0);
      REQUIRE(m.fk(q).norm() <= m.reach() + 1e-12);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("model: FK then the TSEF's IK branches reach the point", "[models]",
                        ArmModel) {
  using M = TestType;
  std::mt19937_64 rng(12);
  for (const M& m : two_models<M>()) {
    TsefDefinition def;
    def.model = m;
    def.field = find_model(M::kName)->paper_csef();
    def.p0 = TaskVector::Zero(M::kTaskDim);
    const TsefSolver solver(def);
    REQUIRE(solver.ok());
    for (int k = 0; k < 200; ++k) {
      const typename M::Joints q = random_joints(m, rng);
      const TaskVector p = m.fk(q);
      const TsefSample s = solver.solve(p);
      REQUIRE(s.reachable());
      const typename M::Joints q_star = s.q_star;
      REQUIRE((m.fk(q_star) - m.fk(q)).norm() < 1e-9);
      for (int i = 0; i < M::kDof; ++i) {
        REQUIRE(q_star[i] >= m.info().lower[i]);
        REQUIRE(q_star[i] <= m.info().upper[i]);
      }
      // q reaches p within the limits, so the minimum over the IK solutions is no worse.
      const JointVector qv = q;
      REQUIRE(s.value <= evaluate(def.field, qv).value + 1e-9);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("model: the left arm is the sagittal mirror of the right", "[models]",
                        ArmModel) {
  using M = TestType;
  const M right = built<M>(odd_subject<M>(Side::Right));
  const M left = built<M>(odd_subject<M>(Side::Left));
  CHECK(right.side() == Side::Right);
  CHECK(left.side() == (M::kHasSides ? Side::Left : Side::Right));
  CHECK(left.info().lower == right.info().lower);
  CHECK(left.info().upper == right.info().upper);
  typename M::Task mirror = M::Task::Ones();
  if (M::kHasSides) mirror[1] = -1.0;  // y -> -y, the joints unchanged
  std::mt19937_64 rng(13);
  for (int k = 0; k < 200; ++k) {
    const typename M::Joints q = random_joints(right, rng);
    REQUIRE((left.fk(q) - mirror.asDiagonal() * right.fk(q)).norm() < 1e-15);
    REQUIRE((left.jacobian(q) - mirror.asDiagonal() * right.jacobian(q)).norm() < 1e-15);
  }
}

TEMPLATE_LIST_TEST_CASE("model: recorded parameters rebuild the same model", "[models]", ArmModel) {
  using M = TestType;
  std::mt19937_64 rng(14);
  for (const M& m : two_models<M>()) {
    const ModelEntry& e = model_entry(ArmModel(m));
    Result<ArmModel> back = e.from_parameters(m.parameters(), m.info().lower, m.info().upper);
    REQUIRE(back.ok());
    const M& r = std::get<M>(back.value());
    CHECK(r.side() == m.side());
    CHECK(r.info().lower == m.info().lower);
    CHECK(r.info().upper == m.info().upper);
    for (int k = 0; k < 50; ++k) {
      const typename M::Joints q = random_joints(m, rng);
      REQUIRE(r.fk(q) == m.fk(q));
    }
    // Every parameter is required.
    for (std::size_t drop = 0; drop < m.parameters().size(); ++drop) {
      ModelParameters p = m.parameters();
      const std::string name = p[drop].name;
      p.erase(p.begin() + static_cast<std::ptrdiff_t>(drop));
      CHECK(e.from_parameters(p, m.info().lower, m.info().upper).error() ==
            "attribute '" + name + "' is missing");
    }
  }
}
