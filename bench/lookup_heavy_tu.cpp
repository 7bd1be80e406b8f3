// bench_lookup_heavy's query loops, in a translation unit that also holds other heavy code,
// as a controller's would (dense decompositions of a 6- and 7-DoF arm's matrices), and that
// is compiled with GCC's inlining growth limits at zero (bench/runtime.cmake): the state of a
// large caller whose "inline-unit-growth limit" is reached. Only what the runtime forces
// inline (the multilinear query) lands in these loops; the Hermite query is a call anyway.
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include "lookup_passes.hpp"

namespace csef::bench {

CSEF_BENCH_LOOKUP_PASSES(, 2)
CSEF_BENCH_LOOKUP_PASSES(, 3)
CSEF_BENCH_LOOKUP_PASSES(, 4)

namespace {

template <int N>
double decompositions(double seed) {
  using M = Eigen::Matrix<double, N, N>;
  M a;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) a(i, j) = seed * (i + 1) - 0.3 * j * j + (i == j ? N : 0);
  }
  const M spd = a * a.transpose() + M::Identity();
  const Eigen::Matrix<double, N, 1> b = Eigen::Matrix<double, N, 1>::LinSpaced(seed, 1.0);
  double s = Eigen::FullPivLU<M>(a).solve(b).sum();
  s += Eigen::ColPivHouseholderQR<M>(a).solve(b).sum();
  s += Eigen::LDLT<M>(spd).solve(b).sum();
  return s;
}

}  // namespace

double heavy_code(double seed) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(9, 9) * seed;
  const double s =
      Eigen::PartialPivLU<Eigen::MatrixXd>(a + 9.0 * Eigen::MatrixXd::Identity(9, 9)).determinant();
  return s + decompositions<6>(seed) + decompositions<7>(seed);
}

}  // namespace csef::bench
