// AnyGrid: the runtime-dimension face of Grid<D> for code that learns D from a file.
// The dimension is dispatched once, at create(): a function pointer to the right Grid<D>
// sampler is stored, so a query costs one indirect call and no switch.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "csef/runtime/grid.hpp"

namespace csef::runtime {

struct AnyGridFactory;  // src/any_grid.cpp: builds an AnyGrid for one D

class AnyGrid {
 public:
  AnyGrid() = default;

  /// Validates as Grid<D>::create with D = axes.size() (1..7).
  static Result<AnyGrid> create(const std::vector<Axis>& axes, std::vector<float> values,
                                std::vector<float> gradients = {});

  int dim() const noexcept { return dim_; }
  bool empty() const noexcept { return dim_ == 0; }

  /// q and gradient point to dim() doubles; gradient may be null. noexcept, no allocation.
  /// An empty grid returns NotLoaded with value 0.
  /// Same rules and bit-identical results as Grid<dim()>::sample (q in axis units, value in
  /// field units, gradient in field units per axis unit). `value` may also be null.
  Status sample(const double* q, double* value, double* gradient) const noexcept;
  /// Checked variant for callers whose query size is only known at run time: q.size() (and
  /// gradient.size() unless it is empty) must equal dim(), otherwise DimensionMismatch with
  /// value 0 and a zero gradient. An empty grid answers NotLoaded first. noexcept, no
  /// allocation.
  Status sample(std::span<const double> q, double* value,
                std::span<double> gradient = {}) const noexcept;
  /// As Grid<D>::sample_batch.
  void sample_batch(const double* q, std::size_t n, double* values, double* gradients,
                    Status* status) const noexcept;

  /// As Grid<D>::set_interpolation. Copies of an AnyGrid share the grid data; if this
  /// copy shares it, the grid is first copied so other copies keep their mode (copy on
  /// write, so no thread sampling through another copy ever sees the change). Not RT.
  Result<void> set_interpolation(Interpolation mode);
  Interpolation interpolation() const noexcept { return mode_; }

  /// The typed grid, or nullptr when D != dim().
  template <int D>
  const Grid<D>* as() const noexcept;

  const std::vector<Axis>& axes() const noexcept { return axes_; }

 private:
  friend struct AnyGridFactory;

  std::shared_ptr<void> grid_;  // a Grid<dim_>, type-erased; shared so AnyGrid copies cheaply
  std::vector<Axis> axes_;
  int dim_ = 0;
  Status (*sample_fn_)(const void*, const double*, double*, double*) noexcept = nullptr;
  void (*batch_fn_)(const void*, const double*, std::size_t, double*, double*,
                    Status*) noexcept = nullptr;
  Result<void> (*mode_fn_)(void*, Interpolation) = nullptr;
  std::shared_ptr<void> (*clone_fn_)(const void*) = nullptr;
  Interpolation mode_ = Interpolation::Multilinear;
  bool has_gradients_ = false;
};

}  // namespace csef::runtime

#include "csef/runtime/any_grid_impl.hpp"  // as<D>()
