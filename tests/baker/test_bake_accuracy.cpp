// Accuracy of baked fields against the analytic CSEF, for both paper presets at the
// default resolution of configs/, and second-order convergence away from the
// non-differentiable set (the boundary of Omega, or q_opt for a point region).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "csef/baker/bake_csef.hpp"
#include "csef/verify/csef_verify.hpp"
#include "csef/fields/models/planar2/planar_arm2.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"
#include "csef/runtime/any_grid.hpp"

using namespace csef;

namespace {

runtime::AnyGrid bake_grid(const fields::CsefDefinition& f, const fields::ModelInfo& m,
                           const std::vector<int>& points) {
  auto g = baker::make_grid(m.lower, m.upper, points);
  REQUIRE(g.ok());
  baker::BakeOptions o;
  o.quiet = true;
  auto b = baker::bake_csef(f, g.value(), o);
  REQUIRE(b.ok());
  auto grid = runtime::AnyGrid::create(g->axes, std::move(b->values), std::move(b->gradients));
  REQUIRE(grid.ok());
  return std::move(grid.value());
}

// Weighted distance of q from the field's non-differentiable set.
double distance_to_kink(const fields::CsefDefinition& f, const fields::JointVector& q) {
  const double r = f.weights.cwiseProduct(q - f.region.center).norm();
  return std::abs(r - f.region.epsilon);
}

double weighted_diagonal(const fields::CsefDefinition& f, const runtime::AnyGrid& g) {
  double s = 0;
  for (int i = 0; i < g.dim(); ++i) s += std::pow(f.weights[i] * g.axes()[i].spacing(), 2);
  return std::sqrt(s);
}

struct Errors {
  double max_value = 0;
  double max_angle_deg = 0;
};

// Errors at random points whose weighted distance from the kink is at least `margin` and
// that lie outside Omega (inside, the unsigned field is flat and has no direction).
Errors errors_away_from_kink(const fields::CsefDefinition& f, const runtime::AnyGrid& g,
                             double margin, int samples, const fields::JointVector& lo,
                             const fields::JointVector& hi) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  Errors e;
  fields::JointVector q(g.dim()), grad(g.dim());
  for (int k = 0; k < samples;) {
    for (int i = 0; i < g.dim(); ++i) q[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
    const auto exact = fields::evaluate(f, q);
    if (distance_to_kink(f, q) < margin || exact.value <= 0) continue;
    ++k;
    double v = 0;
    REQUIRE(g.sample(q.data(), &v, grad.data()) == runtime::Status::Ok);
    e.max_value = std::max(e.max_value, std::abs(v - exact.value));
    const double c = grad.dot(exact.gradient) / (grad.norm() * exact.gradient.norm());
    e.max_angle_deg =
        std::max(e.max_angle_deg, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / std::numbers::pi);
  }
  return e;
}

}  // namespace

TEST_CASE("2-DoF paper field at 181x181: value error within the stated bound") {
  const auto f = fields::paper_planar2_csef();
  const auto g = bake_grid(f, fields::PlanarArm2().info(), {181, 181});
  verify::VerifyOptions o;
  o.samples = 50000;
  const auto r = verify::verify_csef(f, g, o);
  INFO("max value error " << r.random_points.max_abs << " / " << r.cell_midpoints.max_abs
                          << ", bound " << r.bound);
  CHECK(r.passed);
  // Stated bound: half the weighted cell diagonal (0.0247 rad here) plus float rounding.
  CHECK(r.bound == Approx(0.5 * std::sqrt(2.0) * 2 * std::numbers::pi / 180).epsilon(1e-3));
  // Away from the boundary of Omega (3 weighted cell diagonals) the gradient direction
  // is accurate to a few degrees and the value to 1e-3 rad.
  const double diag = weighted_diagonal(f, g);
  const auto e = errors_away_from_kink(f, g, 3 * diag, 20000, fields::JointVector::Constant(2, -3.1),
                                       fields::JointVector::Constant(2, 3.1));
  INFO("away from the boundary: value " << e.max_value << " angle " << e.max_angle_deg);
  CHECK(e.max_value < 1e-3);
  CHECK(e.max_angle_deg < 2.0);
}

TEST_CASE("4-DoF paper field at 33^4: value error within the stated bound") {
  const auto f = fields::paper_upper_limb4_csef();
  const fields::UpperLimb4 arm;
  const auto g = bake_grid(f, arm.info(), {33, 33, 33, 33});
  verify::VerifyOptions o;
  o.samples = 50000;
  const auto r = verify::verify_csef(f, g, o);
  INFO("max value error " << r.random_points.max_abs << " / " << r.cell_midpoints.max_abs
                          << ", bound " << r.bound);
  CHECK(r.passed);
  const double diag = weighted_diagonal(f, g);
  const auto e = errors_away_from_kink(f, g, 3 * diag, 20000, arm.info().lower, arm.info().upper);
  INFO("away from q_opt: value " << e.max_value << " angle " << e.max_angle_deg);
  CHECK(e.max_value < 0.02);
  CHECK(e.max_angle_deg < 15.0);
}

TEST_CASE("second-order convergence away from the kink: halving h cuts the error ~4x") {
  // 2-DoF ball: points in a shell 1.0 .. 2.0 rad from q_opt (0.5 .. 1.5 from the boundary).
  const auto f2 = fields::paper_planar2_csef();
  const auto m2 = fields::PlanarArm2().info();
  double prev = 0;
  for (int n : {46, 91, 181}) {  // spacing 2 pi / 45, / 90, / 180: exactly halved
    const auto g = bake_grid(f2, m2, {n, n});
    const auto e = errors_away_from_kink(f2, g, 0.5, 20000, fields::JointVector::Constant(2, -1.2),
                                         fields::JointVector::Constant(2, 2.6));
    if (prev > 0) {
      INFO("n = " << n << ": error " << e.max_value << ", ratio " << prev / e.max_value);
      CHECK(prev / e.max_value > 3.0);
      CHECK(prev / e.max_value < 5.0);
    }
    prev = e.max_value;
  }
  // 4-DoF cone: points at least 1 rad (weighted) from q_opt.
  const auto f4 = fields::paper_upper_limb4_csef();
  const auto m4 = fields::UpperLimb4().info();
  prev = 0;
  for (int n : {9, 17, 33}) {
    const auto g = bake_grid(f4, m4, {n, n, n, n});
    const auto e = errors_away_from_kink(f4, g, 1.0, 20000, m4.lower, m4.upper);
    if (prev > 0) {
      INFO("n = " << n << ": error " << e.max_value << ", ratio " << prev / e.max_value);
      CHECK(prev / e.max_value > 3.0);
      CHECK(prev / e.max_value < 5.0);
    }
    prev = e.max_value;
  }
}
