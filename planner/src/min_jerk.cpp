#include "csef/planner/min_jerk.hpp"

#include <algorithm>
#include <cmath>

namespace csef::planner {

namespace {
double phase(double s) noexcept { return s * s * s * (10.0 + s * (-15.0 + 6.0 * s)); }
}  // namespace

double min_jerk_phase_rate(double s) noexcept {
  s = std::clamp(s, 0.0, 1.0);
  return 30.0 * s * s * (1.0 - s) * (1.0 - s);
}

double min_jerk_phase_acceleration(double s) noexcept {
  s = std::clamp(s, 0.0, 1.0);
  return 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
}

MinJerkState min_jerk_state(const fields::TaskVector& x0, const fields::TaskVector& xf, double T,
                            double t) noexcept {
  MinJerkState st;
  const fields::TaskVector d = xf - x0;
  if (!(T > 0.0) || !std::isfinite(T)) {
    st.position = x0;
    st.velocity = fields::TaskVector::Zero(x0.size());
    st.acceleration = fields::TaskVector::Zero(x0.size());
    return st;
  }
  const double s = std::clamp(t / T, 0.0, 1.0);
  st.position = x0 + d * phase(s);
  st.velocity = d * (min_jerk_phase_rate(s) / T);
  st.acceleration = d * (min_jerk_phase_acceleration(s) / (T * T));
  return st;
}

}  // namespace csef::planner
