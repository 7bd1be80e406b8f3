// Cubic Hermite interpolation: exactness on its polynomial space, C1 continuity across cell
// faces, analytic gradient against finite differences, and the fallback without gradients.
#include <algorithm>
#include <array>
#include <cmath>

#include <catch2/catch.hpp>

#include "csef/runtime/grid.hpp"
#include "test_util.hpp"

namespace csef::runtime::test {
namespace {

// A grid with random (not smooth) values in [-1, 1) and gradients in [-3, 3) on `axes`.
template <int D>
Grid<D> random_hermite_grid(std::mt19937_64& rng, const std::array<Axis, D>& axes) {
  const std::size_t n = node_count<D>(axes);
  return make_grid<D>(axes, random_values(rng, n), random_values(rng, n * D, -3.0, 3.0));
}

// p(x) = 2 - 3x + 1.5x^2 + 0.5x^3: on nodes that are multiples of 1/2 its values and
// derivatives are exact floats.
double cubic(double x) { return 2.0 - 3.0 * x + 1.5 * x * x + 0.5 * x * x * x; }
double cubic_derivative(double x) { return -3.0 + 3.0 * x + 1.5 * x * x; }

TEST_CASE("hermite reproduces a 1-D cubic exactly", "[runtime][hermite]") {
  const Axis axis{-1.0, 2.5, 8};  // h = 0.5
  std::vector<float> v, g;
  for (int i = 0; i < axis.count; ++i) {
    v.push_back(static_cast<float>(cubic(axis.node(i))));
    g.push_back(static_cast<float>(cubic_derivative(axis.node(i))));
    REQUIRE(static_cast<double>(v.back()) == cubic(axis.node(i)));
    REQUIRE(static_cast<double>(g.back()) == cubic_derivative(axis.node(i)));
  }
  const Grid<1> grid = make_grid<1>({axis}, v, g);
  std::mt19937_64 rng(11);
  for (int i = 0; i < 5000; ++i) {
    const double x = uniform(rng, axis.min, axis.max);
    const Sample<1> s = grid.sample_hermite(Vec<1>(x));
    REQUIRE(s.status == Status::Ok);
    REQUIRE(s.value == Approx(cubic(x)).epsilon(0.0).margin(1e-12));
    REQUIRE(s.gradient[0] == Approx(cubic_derivative(x)).epsilon(0.0).margin(1e-12));
  }
}

TEST_CASE("hermite reproduces a sum of 1-D cubics in 3-D exactly", "[runtime][hermite]") {
  // Mixed derivatives of a separable sum are zero, so the zero-twist element is exact.
  const std::array<Axis, 3> axes{Axis{-1.0, 2.5, 8}, Axis{-2.0, 1.0, 7}, Axis{0.0, 2.0, 5}};
  const std::array<double, 3> scale{1.0, -0.5, 2.0};
  auto f = [&](const Vec<3>& q) {
    return scale[0] * cubic(q[0]) + scale[1] * cubic(q[1] + 0.5) + scale[2] * cubic(q[2] - 1.0);
  };
  auto df = [&](const Vec<3>& q) {
    return Vec<3>(scale[0] * cubic_derivative(q[0]), scale[1] * cubic_derivative(q[1] + 0.5),
                  scale[2] * cubic_derivative(q[2] - 1.0));
  };
  const std::size_t n = node_count<3>(axes);
  std::vector<float> v(n), g(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<3> q = node_point<3>(axes, i);
    v[i] = static_cast<float>(f(q));
    for (int k = 0; k < 3; ++k) g[3 * i + k] = static_cast<float>(df(q)[k]);
  }
  const Grid<3> grid = make_grid<3>(axes, v, g);
  std::mt19937_64 rng(12);
  for (int i = 0; i < 5000; ++i) {
    const Vec<3> q = random_point<3>(rng, axes);
    const Sample<3> s = grid.sample_hermite(q);
    REQUIRE(s.value == Approx(f(q)).epsilon(0.0).margin(1e-11));
    for (int k = 0; k < 3; ++k)
      REQUIRE(s.gradient[k] == Approx(df(q)[k]).epsilon(0.0).margin(1e-11));
  }
}

TEMPLATE_TEST_CASE("hermite reproduces node values and node gradients", "[runtime][hermite]", D1,
                   D2, D3, D4, D5, D6, D7) {
  constexpr int D = TestType::value;
  const std::array<Axis, D> axes = dyadic_axes<D>();
  std::mt19937_64 rng(13 + D);
  const std::size_t n = node_count<D>(axes);
  const std::vector<float> v = random_values(rng, n);
  const std::vector<float> g = random_values(rng, n * D, -3.0, 3.0);
  const Grid<D> grid = make_grid<D>(axes, v, g);
  for (std::size_t i = 0; i < n; ++i) {
    const Sample<D> s = grid.sample_hermite(node_point<D>(axes, i));
    REQUIRE(s.status == Status::Ok);
    REQUIRE(s.value == static_cast<double>(v[i]));
    for (int k = 0; k < D; ++k) {
      REQUIRE(s.gradient[k] == Approx(g[i * D + k]).epsilon(0.0).margin(1e-12));
    }
  }
}

// Largest jump in value and gradient across interior faces perpendicular to each axis.
template <int D, class Sampler>
std::pair<double, double> max_face_jump(const std::array<Axis, D>& axes, Sampler sample,
                                        std::mt19937_64& rng) {
  double value_jump = 0.0, gradient_jump = 0.0;
  for (int i = 0; i < 3000; ++i) {
    Vec<D> q = random_cell_interior<D>(rng, axes, 0.0);
    const int k = std::uniform_int_distribution<int>(0, D - 1)(rng);
    const int face = std::uniform_int_distribution<int>(1, axes[k].count - 2)(rng);
    Vec<D> lo = q, hi = q;
    lo[k] = axes[k].node(face) - 1e-9;
    hi[k] = axes[k].node(face) + 1e-9;
    const Sample<D> a = sample(lo), b = sample(hi);
    value_jump = std::max(value_jump, std::fabs(a.value - b.value));
    gradient_jump =
        std::max(gradient_jump, (a.gradient - b.gradient).template lpNorm<Eigen::Infinity>());
  }
  return {value_jump, gradient_jump};
}

TEMPLATE_TEST_CASE("hermite is C1 across cell faces", "[runtime][hermite]", D2, D3) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(14 + D);
  const std::array<Axis, D> axes = random_axes<D>(rng, 9);
  auto [v, g] = smooth_field<D>(axes);
  const Grid<D> grid = make_grid<D>(axes, v, g);
  const auto [hv, hg] = max_face_jump<D>(
      axes, [&](const Vec<D>& q) { return grid.sample_hermite(q); }, rng);
  // 2e-9 apart: the value moves by ~|grad| 2e-9, the gradient by ~|H''| 2e-9.
  CHECK(hv < 1e-7);
  CHECK(hg < 1e-6);
  // The same probe sees the multilinear gradient jump (C0 only): it can detect a kink.
  const auto [lv, lg] = max_face_jump<D>(
      axes, [&](const Vec<D>& q) { return grid.sample_multilinear(q); }, rng);
  CHECK(lv < 1e-7);
  CHECK(lg > 1e-3);
}

TEMPLATE_TEST_CASE("hermite gradient matches central differences of its value",
                   "[runtime][hermite]", D1, D2, D3, D4, D5, D6, D7) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(15 + D);
  const std::array<Axis, D> axes = random_axes<D>(rng);
  // Random (not smooth) data: the kernel must differentiate its own cubic, whatever it is.
  const Grid<D> grid = random_hermite_grid<D>(rng, axes);
  for (int i = 0; i < 2000; ++i) {
    const Vec<D> q = random_cell_interior<D>(rng, axes, 0.1);
    const Sample<D> s = grid.sample_hermite(q);
    for (int k = 0; k < D; ++k) {
      // Cubic along the axis: central-difference error is step^2/6 |H'''|, about 1e-10 / h here.
      const double h = axes[k].spacing();
      const double step = 1e-5 * h;
      Vec<D> qp = q, qm = q;
      qp[k] += step;
      qm[k] -= step;
      const double fd =
          (grid.sample_hermite(qp).value - grid.sample_hermite(qm).value) / (2 * step);
      INFO("axis " << k << ", h " << h);
      REQUIRE(std::fabs(s.gradient[k] - fd) <= 1e-7 * (1.0 + 1.0 / h));
    }
  }
}

TEST_CASE("hermite falls back to multilinear without gradients", "[runtime][hermite]") {
  std::mt19937_64 rng(16);
  const std::array<Axis, 3> axes = random_axes<3>(rng);
  Grid<3> grid = make_grid<3>(axes, random_values(rng, node_count<3>(axes)));
  REQUIRE_FALSE(grid.has_gradients());
  for (int i = 0; i < 500; ++i) {
    const Vec<3> q = random_point<3>(rng, axes, 0.5);
    const Sample<3> h = grid.sample_hermite(q), l = grid.sample_multilinear(q);
    REQUIRE(same_bits(h.value, l.value));
    REQUIRE(h.gradient == l.gradient);
    REQUIRE(h.status == l.status);
  }
  const Result<void> r = grid.set_interpolation(Interpolation::CubicHermite);
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.error() == "interpolation: cubic Hermite needs node gradients; this grid has none");
  REQUIRE(grid.interpolation() == Interpolation::Multilinear);
  REQUIRE_FALSE(grid.set_interpolation(static_cast<Interpolation>(7)).ok());
}

TEST_CASE("hermite converges faster than multilinear on a smooth field", "[runtime][hermite]") {
  // Not a contract, a sanity check that the cubic is worth its cost: on a smooth field the
  // Hermite gradient error is far below the multilinear one.
  std::mt19937_64 rng(17);
  const std::array<Axis, 2> axes = random_axes<2>(rng, 21);
  auto [v, g] = smooth_field<2>(axes);
  const Grid<2> grid = make_grid<2>(axes, v, g);
  double err_h = 0.0, err_l = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Vec<2> q = random_point<2>(rng, axes);
    const Vec<2> exact = smooth_gradient<2>(q);
    err_h = std::max(err_h, (grid.sample_hermite(q).gradient - exact).norm());
    err_l = std::max(err_l, (grid.sample_multilinear(q).gradient - exact).norm());
  }
  CHECK(err_h < 0.2 * err_l);
}

// The zero-twist element written out term by term (the formula in docs/runtime.md), in long
// double, from the grid's file-layout arrays (values(), gradients()): an independent check of
// the kernel and of the interleaved node records it reads. `abs_sum` is the sum of |term|,
// the scale of the rounding error any evaluation order can make.
struct HermiteLayoutReference {
  long double value = 0.0L;
  std::array<long double, 7> gradient{};
  long double abs_sum = 0.0L;
};

long double hermite_layout_phi(int c, long double t) {
  return c == 0 ? (1 + 2 * t) * (1 - t) * (1 - t) : t * t * (3 - 2 * t);
}
long double hermite_layout_dphi(int c, long double t) {
  return c == 0 ? -6 * t * (1 - t) : 6 * t * (1 - t);
}
long double hermite_layout_psi(int c, long double t) {
  return c == 0 ? t * (1 - t) * (1 - t) : t * t * (t - 1);
}
long double hermite_layout_dpsi(int c, long double t) {
  return c == 0 ? (1 - t) * (1 - 3 * t) : t * (3 * t - 2);
}

template <int D>
HermiteLayoutReference hermite_layout_reference(const Grid<D>& grid, const Vec<D>& q) {
  std::array<int, D> cell;
  std::array<long double, D> t, h;
  std::size_t base = 0, stride = 1;
  std::array<std::size_t, D> strides;
  for (int k = D - 1; k >= 0; --k) {
    strides[k] = stride;
    stride *= static_cast<std::size_t>(grid.axes()[k].count);
  }
  for (int k = 0; k < D; ++k) {
    const Axis& a = grid.axes()[k];
    h[k] = static_cast<long double>(a.spacing());
    // The cell and local coordinate as docs/runtime.md defines them, rounded in double as
    // the runtime rounds them (a different rounding of t would move the value by ~1e-16 of
    // its slope, which the bound below is not about).
    const double x = std::min((q[k] - a.min) * (1.0 / a.spacing()), a.count - 1.0);
    cell[k] = std::min(static_cast<int>(x), a.count - 2);
    t[k] = static_cast<long double>(x - cell[k]);
    base += static_cast<std::size_t>(cell[k]) * strides[k];
  }
  HermiteLayoutReference ref;
  for (int c = 0; c < (1 << D); ++c) {
    std::size_t node = base;
    for (int k = 0; k < D; ++k) node += ((c >> k) & 1) * strides[k];
    // slot -1: f; slot j: g_j (with the psi basis on axis j).
    for (int slot = -1; slot < D; ++slot) {
      const long double data =
          slot < 0 ? grid.values()[node] : grid.gradients()[node * D + slot] * h[slot];
      long double w = 1.0L;
      std::array<long double, D> dw;
      dw.fill(1.0L);
      for (int k = 0; k < D; ++k) {
        const int ck = (c >> k) & 1;
        const long double b =
            k == slot ? hermite_layout_psi(ck, t[k]) : hermite_layout_phi(ck, t[k]);
        const long double db =
            k == slot ? hermite_layout_dpsi(ck, t[k]) : hermite_layout_dphi(ck, t[k]);
        for (int m = 0; m < D; ++m) dw[m] *= m == k ? db : b;
        w *= b;
      }
      ref.value += w * data;
      ref.abs_sum += std::fabs(w * data);
      for (int m = 0; m < D; ++m) ref.gradient[m] += dw[m] * data / h[m];
    }
  }
  return ref;
}

TEMPLATE_TEST_CASE("hermite on interleaved records matches the term-by-term element",
                   "[runtime][hermite]", D1, D2, D3, D4, D5, D6, D7) {
  constexpr int D = TestType::value;
  std::mt19937_64 rng(18 + D);
  const std::array<Axis, D> axes = random_axes<D>(rng);
  const std::size_t n = node_count<D>(axes);
  const Grid<D> grid = random_hermite_grid<D>(rng, axes);
  for (int i = 0; i < 3000; ++i) {
    // Random points, nodes and the upper faces (the last record of the array included).
    Vec<D> q = random_point<D>(rng, axes);
    if (i % 3 == 1) q = node_point<D>(axes, static_cast<std::size_t>(rng() % n));
    if (i % 3 == 2) {
      const int k = static_cast<int>(rng() % D);
      q[k] = axes[k].max;
    }
    for (int k = 0; k < D; ++k) q[k] = std::min(q[k], axes[k].max);
    if (i == 0) q = node_point<D>(axes, n - 1);
    const Sample<D> s = grid.sample_hermite(q);
    const HermiteLayoutReference ref = hermite_layout_reference<D>(grid, q);
    REQUIRE(s.status == Status::Ok);
    // Stated bound: 1e-13 of the sum of |terms| (about 450 ulp of double; the kernel's
    // rounding error is a few ulp per term, and a wrong record slot is off by O(1)).
    const double bound = 1e-13 * static_cast<double>(ref.abs_sum) + 1e-300;
    REQUIRE(std::fabs(s.value - static_cast<double>(ref.value)) <= bound);
    for (int k = 0; k < D; ++k) {
      const double hk = axes[k].spacing();
      REQUIRE(std::fabs(s.gradient[k] - static_cast<double>(ref.gradient[k])) <= bound / hk * 8);
    }
  }
}

}  // namespace
}  // namespace csef::runtime::test
