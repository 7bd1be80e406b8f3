#include "csef/baker/distance_transform_1d.hpp"

#include <limits>

namespace csef::baker {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The FH lower envelope for vertices at positions pos(q) (non-decreasing) with offsets
// val(q), q = 0..m-1. One template for the on-grid and the sub-cell pass so that both use
// the same arithmetic. In-place safe (out may alias val): all inputs are read while the
// envelope is built, before the first output is written.
template <class Pos, class Val>
void lower_envelope(Pos pos, Val val, int m, int n, double a, double* out, int* argmin,
                    EnvelopeScratch& s) noexcept {
  const auto need = static_cast<std::size_t>(m > 0 ? m : 1);
  if (s.vertex.size() < need) {
    // The only allocation: the first line a thread sees, or a longer one.
    s.vertex.resize(need);
    s.value.resize(need);
    s.source.resize(need);
    s.boundary.resize(need);
  }
  double* vx = s.vertex.data();
  double* fv = s.value.data();
  int* src = s.source.data();
  double* bd = s.boundary.data();
  const double a2 = a * a;

  int k = -1;  // index of the rightmost parabola of the envelope so far
  for (int q = 0; q < m; ++q) {
    const double fq = val(q);
    if (!(fq < kInf)) continue;  // +inf is never a minimiser
    const double pq = pos(q);
    double z = -kInf;
    bool dominated = false;
    while (k >= 0) {
      const double pv = vx[k];
      if (pq == pv) {
        // Coincident vertices (a crossing exactly at a node, seen from both edges): the
        // lower offset is lower everywhere, keep one.
        if (fq >= fv[k]) {
          dominated = true;
          break;
        }
        --k;
        continue;
      }
      // Where the parabolas of v and q meet, in the weighted form of FH:
      //   s = (f_q - f_v + a^2 (q^2 - v^2)) / (2 a^2 (q - v)).
      z = ((fq - fv[k]) + a2 * (pq - pv) * (pq + pv)) / (2.0 * a2 * (pq - pv));
      if (k > 0 && z <= bd[k]) {
        --k;  // v is nowhere lowest any more
        continue;
      }
      break;
    }
    if (dominated) continue;
    if (k < 0) z = -kInf;
    ++k;
    vx[k] = pq;
    fv[k] = fq;
    src[k] = q;
    bd[k] = z;
  }

  if (k < 0) {
    for (int x = 0; x < n; ++x) {
      out[x] = kInf;
      if (argmin) argmin[x] = -1;
    }
    return;
  }
  int j = 0;
  for (int x = 0; x < n; ++x) {
    const double xd = static_cast<double>(x);
    while (j < k && bd[j + 1] < xd) ++j;
    const double dx = a * (xd - vx[j]);
    out[x] = dx * dx + fv[j];
    if (argmin) argmin[x] = src[j];
  }
}

}  // namespace

void envelope_1d(double* f, int n, double a, int* argmin, EnvelopeScratch& s) noexcept {
  // The same envelope as lower_envelope, specialised for integer vertices because it is the
  // inner loop of every pass: with g = f / (2 a^2) the intersection
  //   s = (f_q - f_v + a^2 (q^2 - v^2)) / (2 a^2 (q - v)) = (g_q - g_v) / (q - v) + (q + v) / 2
  // and 1 / (q - v) comes from a table, so the loop has no division. Only the choice of
  // parabola depends on s; every output is still the exact value of its parabola.
  const auto need = static_cast<std::size_t>(n > 0 ? n : 1);
  if (s.vertex.size() < need || s.reciprocal.size() < need) {
    s.vertex.resize(need);
    s.value.resize(need);
    s.source.resize(need);
    s.boundary.resize(need);
    s.reciprocal.resize(need);
    for (std::size_t i = 1; i < need; ++i) s.reciprocal[i] = 1.0 / static_cast<double>(i);
  }
  double* gv = s.vertex.data();  // g of each envelope vertex
  double* fv = s.value.data();
  int* src = s.source.data();
  double* bd = s.boundary.data();
  const double* rcp = s.reciprocal.data();
  const double c = 0.5 / (a * a);

  int k = -1;
  for (int q = 0; q < n; ++q) {
    const double fq = f[q];
    if (!(fq < kInf)) continue;
    const double gq = fq * c;
    double z = -kInf;
    while (k >= 0) {
      const int v = src[k];
      z = (gq - gv[k]) * rcp[q - v] + 0.5 * static_cast<double>(q + v);
      if (k > 0 && z <= bd[k]) {
        --k;
        continue;
      }
      break;
    }
    if (k < 0) z = -kInf;
    ++k;
    gv[k] = gq;
    fv[k] = fq;
    src[k] = q;
    bd[k] = z;
  }

  if (k < 0) {
    for (int x = 0; x < n; ++x) {
      f[x] = kInf;
      if (argmin) argmin[x] = -1;
    }
    return;
  }
  int j = 0;
  for (int x = 0; x < n; ++x) {
    const double xd = static_cast<double>(x);
    while (j < k && bd[j + 1] < xd) ++j;
    const double dx = a * static_cast<double>(x - src[j]);
    f[x] = dx * dx + fv[j];
    if (argmin) argmin[x] = src[j];
  }
}

void envelope_1d_points(const double* pos, const double* val, int m, int n, double a, double* out,
                        int* argmin, EnvelopeScratch& scratch) noexcept {
  lower_envelope([pos](int q) { return pos[q]; }, [val](int q) { return val[q]; }, m, n, a, out,
                 argmin, scratch);
}

}  // namespace csef::baker
