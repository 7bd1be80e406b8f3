// AnyGrid: the runtime-dimension face of Grid<D> for code that learns D from a file.
// The dimension is dispatched once, at create(): a function pointer to the right Grid<D>
// sampler is stored, so a query costs one indirect call and no switch.
#pragma once

#include <memory>
#include <vector>

#include "csef/runtime/grid.hpp"

namespace csef::runtime {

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
  Status sample(const double* q, double* value, double* gradient) const noexcept;
  /// As Grid<D>::sample_batch.
  void sample_batch(const double* q, std::size_t n, double* values, double* gradients,
                    Status* status) const noexcept;

  Result<void> set_interpolation(Interpolation mode);

  /// The typed grid, or nullptr when D != dim().
  template <int D>
  const Grid<D>* as() const noexcept;

  const std::vector<Axis>& axes() const noexcept { return axes_; }

 private:
  std::shared_ptr<void> grid_;  // a Grid<dim_>, type-erased; shared so AnyGrid copies cheaply
  std::vector<Axis> axes_;
  int dim_ = 0;
  Status (*sample_fn_)(const void*, const double*, double*, double*) noexcept = nullptr;
  void (*batch_fn_)(const void*, const double*, std::size_t, double*, double*,
                    Status*) noexcept = nullptr;
  Result<void> (*mode_fn_)(void*, Interpolation) = nullptr;
};

}  // namespace csef::runtime
