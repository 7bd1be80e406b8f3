// Grid<D>: a baked field on a regular D-dimensional grid, owning its data, answering
// value + analytic gradient lookups (n-linear, or C1 cubic Hermite when node gradients
// are stored). Real-time safe: sample() is noexcept, allocates nothing, takes no lock and
// does no I/O; concurrent sample() calls on one const Grid are safe.
//
// API CONTRACT (implementation owned by runtime/; see docs/runtime.md for the rules):
//   * Memory layout: row-major, axis 0 slowest, axis D-1 fastest (the HDF5 dataset order).
//   * values: one float per node. gradients: empty, or D floats per node (node-major).
//     (With gradients, the grid also keeps an interleaved copy for the Hermite kernel.)
//   * Out of bounds: q is clamped to the box; value = f(qc) + grad f(qc) . (q - qc);
//     gradient = grad f(qc); status OutOfBounds.
//   * NaN/inf coordinate: value = max node value, gradient = 0, status InvalidInput.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "csef/runtime/axis.hpp"
#include "csef/runtime/max_dim.hpp"
#include "csef/runtime/result.hpp"
#include "csef/runtime/status.hpp"

namespace csef::runtime {

enum class Interpolation : std::uint8_t {
  Multilinear = 0,   ///< C0; value and gradient from the 2^D cell corners
  CubicHermite = 1,  ///< C1; needs stored node gradients (tensor-product cubic Hermite)
};

/// Result of one query. All members are always finite.
template <int D>
struct Sample {
  double value = 0.0;                                                          ///< field units
  Eigen::Matrix<double, D, 1> gradient = Eigen::Matrix<double, D, 1>::Zero();  ///< per axis unit
  Status status = Status::NotLoaded;
};

template <int D>
class Grid {
  static_assert(D >= 1 && D <= kMaxDim, "csef grids have 1 to 7 dimensions");

 public:
  using Point = Eigen::Matrix<double, D, 1>;

  Grid() = default;

  /// Validates and takes ownership. Errors (one line each): an invalid axis, values.size()
  /// != product of counts, gradients neither empty nor D * values.size(), a non-finite
  /// value or gradient.
  static Result<Grid> create(const std::array<Axis, D>& axes, std::vector<float> values,
                             std::vector<float> gradients = {});

  /// Value and gradient at q (axis units) with the grid's interpolation mode.
  Sample<D> sample(const Point& q) const noexcept;
  Sample<D> sample_multilinear(const Point& q) const noexcept;
  /// Falls back to multilinear when no gradients are stored.
  Sample<D> sample_hermite(const Point& q) const noexcept;

  /// n queries, q row-major (n x D); writes n values, n x D gradients, n statuses.
  /// Any output pointer may be null to skip it.
  void sample_batch(const double* q, std::size_t n, double* values, double* gradients,
                    Status* status) const noexcept;

  /// Chooses the mode used by sample(); CubicHermite without gradients fails. Not RT.
  Result<void> set_interpolation(Interpolation mode);
  Interpolation interpolation() const noexcept { return mode_; }

  const std::array<Axis, D>& axes() const noexcept { return axes_; }
  const std::vector<float>& values() const noexcept { return values_; }
  const std::vector<float>& gradients() const noexcept { return gradients_; }
  bool has_gradients() const noexcept { return !gradients_.empty(); }
  bool empty() const noexcept { return values_.empty(); }
  std::size_t node_count() const noexcept { return values_.size(); }
  double max_value() const noexcept { return max_value_; }

 private:
  static constexpr std::array<double, D> filled(double v) noexcept {
    std::array<double, D> a{};
    a.fill(v);
    return a;
  }

  // The query path: one bounds test per axis, then the in-box kernel (hot), or the cold
  // path for everything unusual: out of bounds, NaN/inf, empty grid. The multilinear path is
  // force-inlined into the caller (small); the Hermite path is one call into the library
  // (hermite_query, compiled there with its kernel flattened), so neither depends on how
  // much inlining budget the caller's translation unit has left.
  template <bool kHermite>
  Sample<D> evaluate(const Point& q) const noexcept;
  template <bool kHermite>
  Sample<D> interior(const Point& q) const noexcept;
  template <bool kHermite>
  Sample<D> evaluate_outside(const Point& q) const noexcept;
  Sample<D> hermite_query(const Point& q) const noexcept;

  // Box bounds for the fast-path test. An empty grid's box, default-constructed or moved
  // from, is inverted (+inf, -inf): every query of it fails the test and reaches the cold
  // path, which answers NotLoaded. Moving resets the source, so a moved-from Grid (whose
  // vectors are empty) can never take the fast path into missing data.
  struct Box {
    std::array<double, D> lo = filled(std::numeric_limits<double>::infinity());
    std::array<double, D> hi = filled(-std::numeric_limits<double>::infinity());

    Box() = default;
    Box(const Box&) = default;
    Box& operator=(const Box&) = default;
    Box(Box&& other) noexcept : lo(other.lo), hi(other.hi) { other.reset(); }
    Box& operator=(Box&& other) noexcept {
      if (this != &other) {
        lo = other.lo;
        hi = other.hi;
        other.reset();
      }
      return *this;
    }
    void reset() noexcept {
      lo = filled(std::numeric_limits<double>::infinity());
      hi = filled(-std::numeric_limits<double>::infinity());
    }
    bool inverted() const noexcept { return !(lo[0] <= hi[0]); }
  };

  std::array<Axis, D> axes_{};
  Box box_;
  std::array<std::size_t, D> strides_{};
  std::array<std::size_t, D> record_strides_{};  // strides_ in floats of records_
  std::array<double, D> inv_spacing_{};
  std::array<double, D> spacing_{};
  std::array<double, D> x_max_{};   // count - 1: the largest cell coordinate
  std::array<int, D> last_cell_{};  // count - 2: the largest cell index
  std::vector<float> values_;
  std::vector<float> gradients_;
  // The Hermite kernel's layout, converted from values_ and gradients_ at create(): one
  // record (f, g_0, ..., g_{D-1}) per node, so a query reads 2^D contiguous records instead
  // of two arrays; padded with a zero to an even float count (D even). Empty
  // without gradients. values_ and gradients_ stay as given (the file layout, which the
  // accessors return and the multilinear kernel reads).
  std::vector<float> records_;
  double max_value_ = 0.0;
  Interpolation mode_ = Interpolation::Multilinear;
};

}  // namespace csef::runtime

#include "csef/runtime/grid_impl.hpp"  // template definitions
