// AnyGrid: one switch on the dimension at create(), then function pointers into the
// matching Grid<D>, so a query costs one indirect call.
#include "csef/runtime/any_grid.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <utility>

namespace csef::runtime {
namespace {

template <int D>
Status sample_thunk(const void* grid, const double* q, double* value, double* gradient) noexcept {
  const Sample<D> s =
      static_cast<const Grid<D>*>(grid)->sample(Eigen::Map<const typename Grid<D>::Point>(q));
  if (value != nullptr) *value = s.value;
  if (gradient != nullptr) {
    Eigen::Map<typename Grid<D>::Point> out(gradient);
    out = s.gradient;
  }
  return s.status;
}

template <int D>
void batch_thunk(const void* grid, const double* q, std::size_t n, double* values,
                 double* gradients, Status* status) noexcept {
  static_cast<const Grid<D>*>(grid)->sample_batch(q, n, values, gradients, status);
}

template <int D>
Result<void> mode_thunk(void* grid, Interpolation mode) {
  return static_cast<Grid<D>*>(grid)->set_interpolation(mode);
}

template <int D>
std::shared_ptr<void> clone_thunk(const void* grid) {
  return std::make_shared<Grid<D>>(*static_cast<const Grid<D>*>(grid));
}

}  // namespace

// Each instantiation of this helper fills an AnyGrid for one D; create() picks one.
struct AnyGridFactory {
  template <int D>
  static Result<AnyGrid> make(const std::vector<Axis>& axes, std::vector<float> values,
                              std::vector<float> gradients) {
    std::array<Axis, D> fixed;
    std::copy(axes.begin(), axes.end(), fixed.begin());
    Result<Grid<D>> grid = Grid<D>::create(fixed, std::move(values), std::move(gradients));
    if (!grid) return make_error(grid.error());
    AnyGrid any;
    any.grid_ = std::make_shared<Grid<D>>(std::move(grid).value());
    any.axes_ = axes;
    any.dim_ = D;
    any.sample_fn_ = &sample_thunk<D>;
    any.batch_fn_ = &batch_thunk<D>;
    any.mode_fn_ = &mode_thunk<D>;
    any.clone_fn_ = &clone_thunk<D>;
    any.has_gradients_ = any.as<D>()->has_gradients();
    return any;
  }
};

Result<AnyGrid> AnyGrid::create(const std::vector<Axis>& axes, std::vector<float> values,
                                std::vector<float> gradients) {
  switch (axes.size()) {
    case 1:
      return AnyGridFactory::make<1>(axes, std::move(values), std::move(gradients));
    case 2:
      return AnyGridFactory::make<2>(axes, std::move(values), std::move(gradients));
    case 3:
      return AnyGridFactory::make<3>(axes, std::move(values), std::move(gradients));
    case 4:
      return AnyGridFactory::make<4>(axes, std::move(values), std::move(gradients));
    case 5:
      return AnyGridFactory::make<5>(axes, std::move(values), std::move(gradients));
    case 6:
      return AnyGridFactory::make<6>(axes, std::move(values), std::move(gradients));
    case 7:
      return AnyGridFactory::make<7>(axes, std::move(values), std::move(gradients));
    default:
      break;
  }
  return make_error("axes: " + std::to_string(axes.size()) + " given, csef grids have 1 to " +
                    std::to_string(kMaxDim));
}

Status AnyGrid::sample(const double* q, double* value, double* gradient) const noexcept {
  if (sample_fn_ == nullptr) {
    if (value != nullptr) *value = 0.0;
    return Status::NotLoaded;
  }
  return sample_fn_(grid_.get(), q, value, gradient);
}

Status AnyGrid::sample(std::span<const double> q, double* value,
                       std::span<double> gradient) const noexcept {
  const auto dim = static_cast<std::size_t>(dim_);
  if (sample_fn_ == nullptr || q.size() != dim || (!gradient.empty() && gradient.size() != dim)) {
    if (value != nullptr) *value = 0.0;
    std::fill(gradient.begin(), gradient.end(), 0.0);
    return sample_fn_ == nullptr ? Status::NotLoaded : Status::DimensionMismatch;
  }
  return sample_fn_(grid_.get(), q.data(), value, gradient.empty() ? nullptr : gradient.data());
}

void AnyGrid::sample_batch(const double* q, std::size_t n, double* values, double* gradients,
                           Status* status) const noexcept {
  if (batch_fn_ == nullptr) {  // empty: no gradient entries to write (dim() == 0)
    for (std::size_t i = 0; i < n; ++i) {
      if (values != nullptr) values[i] = 0.0;
      if (status != nullptr) status[i] = Status::NotLoaded;
    }
    return;
  }
  batch_fn_(grid_.get(), q, n, values, gradients, status);
}

Result<void> AnyGrid::set_interpolation(Interpolation mode) {
  if (mode_fn_ == nullptr) return make_error("interpolation: the grid is empty (not loaded)");
  if (mode == mode_) return {};
  if (mode == Interpolation::CubicHermite && !has_gradients_) {
    return mode_fn_(grid_.get(), mode);  // fails without touching the grid, with its message
  }
  // Copy on write: the mode lives in the shared Grid, and another AnyGrid copy (perhaps
  // in use by a real-time thread) must not see it change underneath it.
  if (grid_.use_count() > 1) {
    std::shared_ptr<void> own = clone_fn_(grid_.get());
    if (Result<void> r = mode_fn_(own.get(), mode); !r) return r;
    grid_ = std::move(own);
  } else if (Result<void> r = mode_fn_(grid_.get(), mode); !r) {
    return r;
  }
  mode_ = mode;
  return {};
}

}  // namespace csef::runtime
