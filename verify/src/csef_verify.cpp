#include "csef/verify/csef_verify.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace csef::verify {
namespace {

struct Accumulator {
  std::vector<double> angles;
  double sum = 0.0, max = 0.0;
  std::uint64_t n = 0;

  void add(const fields::CsefDefinition& field, const runtime::AnyGrid& grid,
           const fields::JointVector& q) {
    double value = 0.0;
    fields::JointVector g(q.size());
    grid.sample(q.data(), &value, g.data());
    const fields::FieldSample exact = fields::evaluate(field, q);
    const double err = std::abs(value - exact.value);
    sum += err;
    max = std::max(max, err);
    ++n;
    const double ng = g.norm(), ne = exact.gradient.norm();
    if (exact.status == fields::FieldStatus::Ok && ng > 0.0 && ne > 0.0) {
      const double c = std::clamp(g.dot(exact.gradient) / (ng * ne), -1.0, 1.0);
      angles.push_back(std::acos(c) * 180.0 / std::numbers::pi);
    }
  }

  ErrorStats stats() {
    ErrorStats s;
    s.count = n;
    s.max_abs = max;
    s.mean_abs = n ? sum / static_cast<double>(n) : 0.0;
    s.angle_count = angles.size();
    if (!angles.empty()) {
      std::sort(angles.begin(), angles.end());
      s.max_angle_deg = angles.back();
      double t = 0.0;
      for (double a : angles) t += a;
      s.mean_angle_deg = t / static_cast<double>(angles.size());
      s.p99_angle_deg =
          angles[static_cast<std::size_t>(0.99 * static_cast<double>(angles.size() - 1))];
    }
    return s;
  }
};

}  // namespace

double default_value_bound(const fields::CsefDefinition& field, const runtime::AnyGrid& grid,
                           double max_abs_value) {
  double diag2 = 0.0;
  for (int i = 0; i < grid.dim(); ++i) {
    const double wh = field.weights[i] * grid.axes()[static_cast<std::size_t>(i)].spacing();
    diag2 += wh * wh;
  }
  return 0.5 * std::sqrt(diag2) + max_abs_value * std::ldexp(1.0, -23);
}

VerifyReport verify_csef(const fields::CsefDefinition& field, const runtime::AnyGrid& grid,
                         const VerifyOptions& options) {
  const int d = grid.dim();
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Accumulator random, mid;
  fields::JointVector q(d);
  for (std::uint64_t k = 0; k < options.samples; ++k) {
    for (int i = 0; i < d; ++i) {
      const runtime::Axis& a = grid.axes()[static_cast<std::size_t>(i)];
      q[i] = a.min + unit(rng) * (a.max - a.min);
    }
    random.add(field, grid, q);
    for (int i = 0; i < d; ++i) {
      const runtime::Axis& a = grid.axes()[static_cast<std::size_t>(i)];
      std::uniform_int_distribution<int> cell(0, a.count - 2);
      q[i] = a.node(cell(rng)) + 0.5 * a.spacing();
    }
    mid.add(field, grid, q);
  }
  VerifyReport r;
  r.random_points = random.stats();
  r.cell_midpoints = mid.stats();
  double max_abs = 0.0;
  // max |f| (for the float32 rounding term) of a convex region's distance, a convex
  // function, is attained at a corner of the box.
  for (std::uint64_t corner = 0; corner < (1ull << d); ++corner) {
    for (int i = 0; i < d; ++i) {
      const runtime::Axis& a = grid.axes()[static_cast<std::size_t>(i)];
      q[i] = (corner >> i) & 1 ? a.max : a.min;
    }
    max_abs = std::max(max_abs, std::abs(fields::evaluate(field, q).value));
  }
  const double lossy = options.quantize_error >= 0.0 ? options.quantize_error : NAN;
  r.bound = default_value_bound(field, grid, max_abs) + lossy;
  r.tolerance = options.tolerance >= 0.0 ? options.tolerance : r.bound;
  // A bound made infinite (or NaN) by absurd metadata would pass anything: never PASS then.
  r.passed = std::isfinite(r.tolerance) && std::isfinite(lossy) &&
             std::max(r.random_points.max_abs, r.cell_midpoints.max_abs) <= r.tolerance;
  return r;
}

}  // namespace csef::verify
