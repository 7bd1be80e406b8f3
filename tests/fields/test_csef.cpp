// The analytic CSEF against independent references: brute-force minimisation of the
// weighted distance over a dense sampling of Omega, and central finite differences of
// the value for the gradient.
#include <catch2/catch.hpp>

#include <numbers>
#include <random>

#include "csef/fields/csef.hpp"
#include "csef/fields/presets.hpp"

using namespace csef::fields;

namespace {

JointVector vec(std::initializer_list<double> v) {
  JointVector out(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

JointVector fd_gradient(const CsefDefinition& f, const JointVector& q, double h = 1e-6) {
  JointVector g(q.size());
  for (int i = 0; i < q.size(); ++i) {
    JointVector a = q, b = q;
    a[i] += h;
    b[i] -= h;
    g[i] = (evaluate(f, a).value - evaluate(f, b).value) / (2 * h);
  }
  return g;
}

}  // namespace

TEST_CASE("paper presets have the paper's parameters") {
  const CsefDefinition p2 = paper_planar2_csef();
  CHECK(p2.region.kind == RegionKind::Ball);
  CHECK(p2.region.epsilon == 0.5);
  CHECK(p2.region.center[0] == std::numbers::pi / 4);
  CHECK(p2.region.center[1] == -std::numbers::pi / 3);
  const CsefDefinition p4 = paper_upper_limb4_csef();
  CHECK(p4.region.kind == RegionKind::Point);
  CHECK(p4.weights[3] == 2.0);
  CHECK(p4.region.center[3] == std::numbers::pi / 6);
  CHECK(validate(p2).ok());
  CHECK(validate(p4).ok());
}

TEST_CASE("ball region: value equals brute-force min over a sampled boundary (2-D)") {
  CsefDefinition f;
  f.region = Region::ball(vec({0.3, -0.2}), 0.5);
  f.weights = vec({1.0, 2.5});
  // Sample the weighted circle ||W (q' - c)|| = eps densely.
  std::vector<JointVector> boundary;
  for (int k = 0; k < 20000; ++k) {
    const double t = 2 * std::numbers::pi * k / 20000.0;
    boundary.push_back(vec({0.3 + 0.5 * std::cos(t) / 1.0, -0.2 + 0.5 * std::sin(t) / 2.5}));
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 100; ++k) {
    const JointVector q = vec({u(rng), u(rng)});
    const FieldSample s = evaluate(f, q);
    const double r = f.weights.cwiseProduct(q - f.region.center).norm();
    double brute = 1e9;
    for (const auto& b : boundary) brute = std::min(brute, f.weights.cwiseProduct(q - b).norm());
    if (r <= 0.5) {
      CHECK(s.value == 0.0);
      CHECK(s.gradient.norm() == 0.0);
    } else {
      CHECK(s.value == Approx(brute).margin(2e-5));
      CHECK((s.gradient - fd_gradient(f, q)).norm() < 1e-6);
      // The closest point lies on the boundary and realises the distance.
      CHECK(f.weights.cwiseProduct(s.closest - f.region.center).norm() == Approx(0.5));
      CHECK(f.weights.cwiseProduct(q - s.closest).norm() == Approx(s.value));
    }
  }
}

TEST_CASE("signed mode: minus the distance to the boundary inside, gradient outward") {
  CsefDefinition f = paper_planar2_csef();
  f.signed_inside = true;
  const JointVector c = f.region.center;
  const FieldSample at_c = evaluate(f, c);
  CHECK(at_c.value == Approx(-0.5));
  CHECK(at_c.status == FieldStatus::GradientUndefined);
  CHECK(at_c.gradient.norm() == 0.0);
  const JointVector q = c + vec({0.1, 0.2});
  const FieldSample s = evaluate(f, q);
  CHECK(s.value == Approx(std::sqrt(0.05) - 0.5));
  CHECK((s.gradient - fd_gradient(f, q)).norm() < 1e-6);
  CHECK(s.status == FieldStatus::Ok);
}

TEST_CASE("point region: weighted cone, undefined gradient at q_opt") {
  const CsefDefinition f = paper_upper_limb4_csef();
  const FieldSample apex = evaluate(f, f.region.center);
  CHECK(apex.value == 0.0);
  CHECK(apex.status == FieldStatus::GradientUndefined);
  CHECK(apex.gradient.allFinite());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const JointVector q = vec({u(rng), u(rng), u(rng), u(rng)});
    const FieldSample s = evaluate(f, q);
    const JointVector d = q - f.region.center;
    const double expect = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + 4 * d[3] * d[3]);
    REQUIRE(s.value == Approx(expect).epsilon(1e-14));
    REQUIRE((s.gradient - fd_gradient(f, q)).norm() < 1e-6);
    // The paper's eq. (5) has unit W^-1-norm: ||W^-1 grad|| = 1 away from Omega.
    REQUIRE(f.weights.cwiseInverse().cwiseProduct(s.gradient).norm() == Approx(1.0));
  }
}

TEST_CASE("box region: brute force outside, nearest-face distance inside (3-D)") {
  CsefDefinition f;
  f.region = Region::box(vec({-0.5, 0.0, 0.2}), vec({0.5, 0.4, 1.0}));
  f.weights = vec({1.0, 2.0, 0.5});
  f.signed_inside = true;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::uniform_real_distribution<double> ub(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const JointVector q = vec({u(rng), u(rng), u(rng)});
    const FieldSample s = evaluate(f, q);
    const bool inside = (q.array() >= f.region.lower.array()).all() &&
                        (q.array() <= f.region.upper.array()).all();
    if (!inside) {
      // brute force over random points of the box plus its clamp-faces
      double brute = 1e9;
      for (int j = 0; j < 40000; ++j) {
        JointVector p(3);
        for (int i = 0; i < 3; ++i) {
          const double t = ub(rng);
          p[i] = f.region.lower[i] + t * (f.region.upper[i] - f.region.lower[i]);
          if (j % 2 == 0) p[i] = std::clamp(q[i], f.region.lower[i], f.region.upper[i]);
          if (j % 4 == 1 && i == j % 3)
            p[i] = std::clamp(q[i], f.region.lower[i], f.region.upper[i]);
        }
        brute = std::min(brute, f.weights.cwiseProduct(q - p).norm());
      }
      REQUIRE(s.value == Approx(brute).margin(1e-12));
      REQUIRE(s.value > 0.0);
    } else {
      double gap = 1e9;
      for (int i = 0; i < 3; ++i)
        gap = std::min({gap, f.weights[i] * (q[i] - f.region.lower[i]),
                        f.weights[i] * (f.region.upper[i] - q[i])});
      REQUIRE(s.value == Approx(-gap));
    }
    if (s.status == FieldStatus::Ok) REQUIRE((s.gradient - fd_gradient(f, q)).norm() < 1e-5);
  }
}

TEST_CASE("invalid input: non-finite q or wrong dimension") {
  const CsefDefinition f = paper_planar2_csef();
  const FieldSample nan = evaluate(f, vec({std::nan(""), 0.0}));
  CHECK(nan.status == FieldStatus::InvalidInput);
  CHECK(nan.value == 0.0);
  CHECK(nan.gradient.allFinite());
  CHECK(evaluate(f, vec({0.0, 0.0, 0.0})).status == FieldStatus::InvalidInput);
  CsefDefinition bad = f;
  bad.weights[1] = -1;
  CHECK(validate(bad).error() == "weights: entry 2 must be positive and finite");
  bad = f;
  bad.region.epsilon = std::nan("");
  CHECK(!validate(bad).ok());
}
