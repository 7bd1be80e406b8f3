// 03 gradient_descent: walk a posture into the ergonomic region Omega by gradient descent
// on the CSEF, q_{t+1} = q_t - a grad f_e(q_t) (paper eq. (2), with the gradient of
// eq. (5)).
//
// The field is the paper's 2-DoF example (section V-A): Omega is the ball of radius 0.5 rad
// around q_opt = (pi/4, -pi/3) with weights (1, 1). With unit weights the gradient has
// unit length outside Omega and points straight away from q_opt, so every step of length a
// brings q exactly a closer to Omega: the walk must end inside Omega (f_e = 0) after
// ceil(f_e(q_0) / a) steps, which the program checks.
#include <cmath>
#include <cstdio>

#include "csef/fields/csef.hpp"
#include "csef/fields/presets.hpp"

int main() {
  const csef::fields::CsefDefinition field = csef::fields::paper_planar2_csef();
  csef::fields::JointVector q(2);
  q << -2.0, 2.5;         // start posture (rad), far from Omega
  const double a = 0.05;  // step size (rad)

  const double f0 = csef::fields::evaluate(field, q).value;
  int steps = 0;
  for (; steps < 1000; ++steps) {
    const csef::fields::FieldSample s = csef::fields::evaluate(field, q);
    if (s.value <= 0.0) break;  // inside Omega: the unsigned field is zero there
    q -= a * s.gradient;        // paper eq. (2)
  }
  const double f_end = csef::fields::evaluate(field, q).value;
  const int expected = static_cast<int>(std::ceil(f0 / a));
  std::printf("start f_e = %.4f rad; after %d steps of %.2f rad: q = (%.4f, %.4f), f_e = %.4f\n",
              f0, steps, a, q[0], q[1], f_end);
  if (f_end != 0.0 || steps != expected) {
    std::printf("FAILED: expected to end inside Omega after %d steps\n", expected);
    return 1;
  }
  std::printf("inside Omega after %d steps, as predicted\n", steps);
  return 0;
}
