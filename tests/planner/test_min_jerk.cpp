// Minimum-jerk quintic: boundary conditions and the peak speed of Flash and Hogan (1985),
// and its derivatives against central differences of the position.
#include <catch2/catch.hpp>

#include "csef/planner/min_jerk.hpp"

using csef::fields::TaskVector;
using csef::planner::min_jerk_state;

namespace {
TaskVector vec3(double x, double y, double z) {
  TaskVector v(3);
  v << x, y, z;
  return v;
}
}  // namespace

TEST_CASE("min-jerk: rest at both ends, on the line, peak speed 15/8 |dx|/T at s = 1/2") {
  const TaskVector x0 = vec3(0.3, -0.2, 1.1), xf = vec3(-0.4, 0.5, 0.2);
  const double T = 1.7;
  const auto a = min_jerk_state(x0, xf, T, 0.0), b = min_jerk_state(x0, xf, T, T);
  CHECK((a.position - x0).norm() == 0.0);
  CHECK((b.position - xf).norm() < 1e-15);
  CHECK(a.velocity.norm() == 0.0);
  CHECK(b.velocity.norm() == 0.0);
  CHECK(a.acceleration.norm() == 0.0);
  CHECK(b.acceleration.norm() < 1e-15);
  const auto mid = min_jerk_state(x0, xf, T, T / 2);
  CHECK(mid.velocity.norm() == Approx(1.875 * (xf - x0).norm() / T).epsilon(1e-14));
  CHECK(mid.acceleration.norm() < 1e-14);                  // the speed peaks there
  CHECK((mid.position - 0.5 * (x0 + xf)).norm() < 1e-15);  // symmetric
  // The speed never exceeds the peak, and every point lies on the segment.
  for (int k = 0; k <= 200; ++k) {
    const auto s = min_jerk_state(x0, xf, T, T * k / 200.0);
    CHECK(s.velocity.norm() <= 1.875 * (xf - x0).norm() / T * (1 + 1e-14));
    const TaskVector d = s.position - x0, u = (xf - x0).normalized();
    CHECK((d - d.dot(u) * u).norm() < 1e-15);
  }
  // Clamped outside [0, T].
  CHECK((min_jerk_state(x0, xf, T, -1.0).position - x0).norm() == 0.0);
  CHECK((min_jerk_state(x0, xf, T, T + 1.0).position - xf).norm() < 1e-15);
}

TEST_CASE("min-jerk: velocity and acceleration are the derivatives of the position") {
  const TaskVector x0 = vec3(0.0, 0.0, 0.0), xf = vec3(1.0, -2.0, 0.5);
  const double T = 2.0, h = 1e-5;
  for (double t : {0.1, 0.5, 0.77, 1.0, 1.3, 1.9}) {
    const auto s = min_jerk_state(x0, xf, T, t);
    const auto p = min_jerk_state(x0, xf, T, t + h), m = min_jerk_state(x0, xf, T, t - h);
    // Central differences: error O(h^2 |x'''|) ~ 1e-10 here, rounding ~1e-16 / h = 1e-11.
    CHECK((s.velocity - (p.position - m.position) / (2 * h)).norm() < 1e-8);
    CHECK((s.acceleration - (p.velocity - m.velocity) / (2 * h)).norm() < 1e-7);
  }
}

TEST_CASE("min-jerk: a non-positive duration rests at the start") {
  const TaskVector x0 = vec3(1, 2, 3), xf = vec3(4, 5, 6);
  for (double T : {0.0, -1.0, std::nan("")}) {
    const auto s = min_jerk_state(x0, xf, T, 0.5);
    CHECK((s.position - x0).norm() == 0.0);
    CHECK(s.velocity.allFinite());
    CHECK(s.acceleration.norm() == 0.0);
  }
}
