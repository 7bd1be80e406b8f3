#include "csef/baker/distance_transform.hpp"

#include <cmath>
#include <string>

#include "distance_transform_passes.hpp"

namespace csef::baker {

Result<std::vector<double>> squared_distance_transform(const GridSpec& grid, std::vector<double> f,
                                                       const std::vector<double>& axis_weight,
                                                       int threads) {
  if (auto ok = detail::check_grid(grid); !ok) return make_error(ok.error());
  const int d = grid.dim();
  if (f.size() != grid.node_count())
    return make_error("distance transform: " + std::to_string(f.size()) + " values for " +
                      std::to_string(grid.node_count()) + " grid nodes");
  if (axis_weight.size() != static_cast<std::size_t>(d))
    return make_error("distance transform: " + std::to_string(axis_weight.size()) +
                      " axis weights for " + std::to_string(d) + " axes");
  for (int i = 0; i < d; ++i)
    if (!std::isfinite(axis_weight[i]) || !(axis_weight[i] > 0))
      return make_error("distance transform: weight of axis " + std::to_string(i + 1) +
                        " must be finite and > 0");
  for (std::size_t i = 0; i < f.size(); ++i)
    if (std::isnan(f[i]) || f[i] == -INFINITY)
      return make_error("distance transform: value of node " + std::to_string(i) +
                        " is NaN or -inf");

  // Fastest axis first: it needs no gather, and after it the lines of the strided passes
  // already hold finite values almost everywhere (cheaper envelopes than on a sparse mask).
  for (int axis = d - 1; axis >= 0; --axis) {
    const double a = axis_weight[axis] * grid.axes[axis].spacing();
    detail::transform_pass(grid, axis, a, f.data(), nullptr, threads);
  }
  return f;
}

}  // namespace csef::baker
