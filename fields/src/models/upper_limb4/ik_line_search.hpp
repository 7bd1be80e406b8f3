// One-dimensional searches used by the swivel IK: Brent's minimiser on a bracket and an
// Illinois (modified regula falsi) root finder on a sign change. Both are header-only
// templates so that the objective (a lambda over the swivel angle) inlines; neither
// allocates nor throws.
#pragma once

#include <cmath>
#include <utility>

namespace csef::fields {

/// Minimum of f on [a, b] found by Brent's method (golden section plus parabolic steps).
/// Returns (x, f(x)) of the best point it evaluated, which is never worse than f(a), f(b)
/// or any interior evaluation. `tol` is the absolute tolerance on x (rad for the swivel).
/// Finds a local minimum inside the bracket: callers pass brackets from a dense sweep so
/// that the bracket holds one basin.
template <class F>
std::pair<double, double> brent_minimize(F&& f, double a, double b, double tol = 1e-10,
                                         int max_iter = 100) noexcept {
  constexpr double kGold = 0.3819660112501051;  // (3 - sqrt 5) / 2
  if (b < a) std::swap(a, b);
  double x = a + kGold * (b - a), w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double d = 0.0, e = 0.0;
  for (int it = 0; it < max_iter; ++it) {
    const double m = 0.5 * (a + b);
    const double t1 = tol + 1e-12 * std::abs(x);
    const double t2 = 2.0 * t1;
    if (std::abs(x - m) <= t2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > t1) {  // try a parabola through x, w, v
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double e_old = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * e_old) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < t2 || b - u < t2) d = (x < m) ? t1 : -t1;
        golden = false;
      }
    }
    if (golden) {
      e = (x < m) ? b - x : a - x;
      d = kGold * e;
    }
    const double u = (std::abs(d) >= t1) ? x + d : x + (d > 0.0 ? t1 : -t1);
    const double fu = f(u);
    if (fu <= fx) {
      if (u < x)
        b = x;
      else
        a = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      if (u < x)
        a = u;
      else
        b = u;
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
  }
  return {x, fx};
}

/// Given g(in) <= 0 < g(out), narrows the bracket by the Illinois method until it is
/// shorter than `tol` and returns the end on the g <= 0 side (so the caller's constraint
/// holds exactly at the returned point). g may have kinks (a max of smooth functions).
template <class G>
double illinois_boundary(G&& g, double in, double out, double tol = 1e-13,
                         int max_iter = 80) noexcept {
  double g_in = g(in), g_out = g(out);
  int side = 0;  // which end was kept last, for the Illinois halving
  for (int it = 0; it < max_iter && std::abs(out - in) > tol; ++it) {
    double x = (g_out - g_in) != 0.0 ? in - g_in * (out - in) / (g_out - g_in) : 0.5 * (in + out);
    // Keep the step strictly inside the bracket; fall back to bisection when it is not.
    const double lo = std::min(in, out), hi = std::max(in, out);
    if (!(x > lo && x < hi)) x = 0.5 * (in + out);
    const double gx = g(x);
    if (gx <= 0.0) {
      in = x;
      g_in = gx;
      if (side == -1) g_out *= 0.5;
      side = -1;
    } else {
      out = x;
      g_out = gx;
      if (side == 1) g_in *= 0.5;
      side = 1;
    }
  }
  return in;
}

}  // namespace csef::fields
