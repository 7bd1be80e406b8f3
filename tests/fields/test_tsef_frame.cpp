// Frame conventions of the TSEF: p0 translates the field, and the left arm is the sagittal
// mirror image of the right one (same joints, y negated).
#include <catch2/catch.hpp>

#include <random>

#include "csef/fields/tsef_presets.hpp"

using namespace csef::fields;

TEST_CASE("tsef: p0 translates the field (both models)") {
  for (auto def : {paper_planar2_tsef(), paper_upper_limb4_tsef()}) {
    const TsefSolver at_origin(def);
    def.p0 = TaskVector::LinSpaced(def.task_dim(), 0.3, -0.2);
    const TsefSolver moved(def);
    REQUIRE(moved.ok());
    std::mt19937_64 rng(51);
    std::uniform_real_distribution<double> u(-0.7, 0.7);
    for (int k = 0; k < 300; ++k) {
      TaskVector t(def.task_dim());
      for (int i = 0; i < t.size(); ++i) t[i] = u(rng);
      const auto a = at_origin.solve(t);
      const auto b = moved.solve(t + def.p0);
      REQUIRE(a.status == b.status);
      CHECK(a.value == Approx(b.value).margin(1e-9));
      CHECK(a.branch_count == b.branch_count);
      CHECK((a.q_star - b.q_star).cwiseAbs().maxCoeff() < 1e-6);
    }
  }
}

TEST_CASE("tsef: the left arm mirrors the right arm in the sagittal plane") {
  const TsefSolver right(paper_upper_limb4_tsef(Side::Right));
  const TsefSolver left(paper_upper_limb4_tsef(Side::Left));
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  int reachable = 0;
  for (int k = 0; k < 500; ++k) {
    TaskVector p(3);
    p << u(rng), u(rng), u(rng);
    TaskVector m = p;
    m[1] = -m[1];
    const auto r = right.solve(p), l = left.solve(m);
    REQUIRE(r.status == l.status);
    if (!r.reachable()) continue;
    ++reachable;
    CHECK(r.value == l.value);
    CHECK(r.q_star == l.q_star);
    CHECK(r.gradient[0] == Approx(l.gradient[0]).margin(1e-12));
    CHECK(r.gradient[1] == Approx(-l.gradient[1]).margin(1e-12));
    CHECK(r.gradient[2] == Approx(l.gradient[2]).margin(1e-12));
    CHECK(l.fk_error < 1e-9);
  }
  CHECK(reachable > 100);
}
