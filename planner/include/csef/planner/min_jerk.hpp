// Minimum-jerk point-to-point motion (Flash and Hogan, J. Neurosci. 5(7), 1985): the
// rest-to-rest quintic x(t) = x0 + (xf - x0)(10 s^3 - 15 s^4 + 6 s^5), s = t / T, the
// trajectory minimising the integral of the squared jerk. Zero velocity and acceleration at
// both ends; peak speed 15/8 |xf - x0| / T at s = 1/2. The PTP baseline (ptp_planner.hpp)
// moves the hand along it.
#pragma once

#include "csef/fields/tsef_gradient.hpp"

namespace csef::planner {

/// d/ds of the phase 10 s^3 - 15 s^4 + 6 s^5: 30 s^2 (1 - s)^2 (s clamped to [0, 1]).
double min_jerk_phase_rate(double s) noexcept;
/// d^2/ds^2 of the phase: 60 s (1 - s)(1 - 2 s) (s clamped to [0, 1]).
double min_jerk_phase_acceleration(double s) noexcept;

/// Position (m), velocity (m/s) and acceleration (m/s^2) of the quintic at one time.
struct MinJerkState {
  fields::TaskVector position;
  fields::TaskVector velocity;
  fields::TaskVector acceleration;
};

/// The state at time t (s) of the motion from x0 to xf (m, same size) in duration T (s,
/// > 0). t is clamped to [0, T], so the hand rests at x0 before and at xf after. A
/// non-positive or non-finite T gives the rest state at x0 (the caller validates T).
MinJerkState min_jerk_state(const fields::TaskVector& x0, const fields::TaskVector& xf, double T,
                            double t) noexcept;

}  // namespace csef::planner
