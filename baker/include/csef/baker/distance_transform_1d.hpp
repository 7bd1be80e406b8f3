// The 1-D building block of the exact squared distance transform (Felzenszwalb and
// Huttenlocher, Theory of Computing 8, 2012): the lower envelope of the parabolas
// (a (x - p))^2 + f_p, sampled at the integer positions x = 0..n-1 of a grid line.
// Every pass of the separable N-D transform is this kernel applied to every grid line of
// one axis, so it is written to run allocation-free on per-thread scratch.
#pragma once

#include <vector>

namespace csef::baker {

/// Reusable working memory of the envelope kernels. One per thread: the kernels resize it
/// on first use and never allocate again for lines no longer than before.
struct EnvelopeScratch {
  std::vector<double> vertex;      ///< position of each envelope parabola (sample units)
  std::vector<double> value;       ///< its offset f_p (squared weighted units)
  std::vector<int> source;         ///< its index among the input vertices
  std::vector<double> boundary;    ///< left end of the interval where it is lowest
  std::vector<double> reciprocal;  ///< 1 / i, so that the on-grid kernel never divides
};

/// Exact 1-D squared transform of one line, in place:
///   f[x] <- min over p in 0..n-1 of (a (x - p))^2 + f[p],   x = 0..n-1.
/// `a` is the axis weight times the node spacing (weighted units per sample step), > 0.
/// f may hold +inf (never a minimiser; an all-inf line stays all-inf); finite values must
/// stay well below 1e300 so that the intersection formula cannot overflow.
/// When `argmin` is not null, argmin[x] receives the minimising p (-1 where f[x] is inf).
/// Ties go to the parabola that is lowest just left of x (deterministic).
void envelope_1d(double* f, int n, double a, int* argmin, EnvelopeScratch& scratch) noexcept;

/// The same with m vertices at real positions pos[0..m) (sample units, non-decreasing)
/// and finite offsets val[0..m): out[x] = min_p (a (x - pos[p]))^2 + val[p] for x = 0..n-1.
/// This is what makes sub-cell boundaries exact: a vertex may sit between two nodes.
/// m = 0 gives all +inf (argmin -1). argmin[x] is an index into pos/val.
void envelope_1d_points(const double* pos, const double* val, int m, int n, double a, double* out,
                        int* argmin, EnvelopeScratch& scratch) noexcept;

}  // namespace csef::baker
