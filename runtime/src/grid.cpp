// Grid<D>: validation (dimension-independent, so it is compiled once) and the explicit
// instantiations of Grid<1..7> that grid_impl.hpp declares extern.
#include "csef/runtime/grid.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace csef::runtime {
namespace detail {
namespace {

// Shortest round-trip text of a double, so messages show the value that was passed.
std::string format_double(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

std::string axis_prefix(int k) { return "axis " + std::to_string(k) + ": "; }

}  // namespace

Result<void> validate_grid(const Axis* axes, int dim, const std::vector<float>& values,
                           const std::vector<float>& gradients) {
  std::size_t nodes = 1;
  for (int k = 0; k < dim; ++k) {
    const Axis& a = axes[k];
    if (a.count < 2) {
      return make_error(axis_prefix(k) + "count " + std::to_string(a.count) + " < 2");
    }
    if (!std::isfinite(a.min)) return make_error(axis_prefix(k) + "min is not finite");
    if (!std::isfinite(a.max)) return make_error(axis_prefix(k) + "max is not finite");
    if (!(a.max > a.min)) {
      return make_error(axis_prefix(k) + "max " + format_double(a.max) + " <= min " +
                        format_double(a.min));
    }
    const double h = a.spacing();
    if (!(std::isfinite(h) && h > 0.0 && std::isfinite(1.0 / h))) {
      return make_error(axis_prefix(k) + "spacing " + format_double(h) + " is not representable");
    }
    const auto count = static_cast<std::size_t>(a.count);
    if (nodes > std::numeric_limits<std::size_t>::max() / count) {
      return make_error(axis_prefix(k) + "node count overflows");
    }
    nodes *= count;
  }
  if (values.size() != nodes) {
    return make_error("values: " + std::to_string(values.size()) + " entries, axes need " +
                      std::to_string(nodes));
  }
  const std::size_t dim_size = static_cast<std::size_t>(dim);
  if (!gradients.empty() && gradients.size() != nodes * dim_size) {
    return make_error("gradients: " + std::to_string(gradients.size()) + " entries, need 0 or " +
                      std::to_string(nodes * dim_size) + " (" + std::to_string(dim) + " per node)");
  }
  double max_abs_value = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return make_error("value at node " + std::to_string(i) + " is not finite");
    }
    max_abs_value = std::max(max_abs_value, std::fabs(static_cast<double>(values[i])));
  }
  double max_abs_gradient = 0.0;
  for (std::size_t i = 0; i < gradients.size(); ++i) {
    if (!std::isfinite(gradients[i])) {
      return make_error("gradient at node " + std::to_string(i / dim_size) + ", axis " +
                        std::to_string(i % dim_size) + " is not finite");
    }
    max_abs_gradient = std::max(max_abs_gradient, std::fabs(static_cast<double>(gradients[i])));
  }
  // Every query output must be finite. Interpolated values and gradients are sums of at
  // most 2^D (D + 1) terms each bounded by |f|/h or |g| h (basis functions are <= 1.5 in
  // magnitude), so a generous finite bound here rules out overflow on the query path.
  const double terms = std::ldexp(16.0 * (dim + 1), dim);
  for (int k = 0; k < dim; ++k) {
    const double h = axes[k].spacing();
    const double bound = terms * (max_abs_value * (1.0 + 1.0 / h) + max_abs_gradient * (1.0 + h));
    if (!std::isfinite(bound)) {
      return make_error(axis_prefix(k) + "spacing " + format_double(h) +
                        " makes the interpolant overflow for these values");
    }
  }
  return {};
}

}  // namespace detail

template class Grid<1>;
template class Grid<2>;
template class Grid<3>;
template class Grid<4>;
template class Grid<5>;
template class Grid<6>;
template class Grid<7>;

}  // namespace csef::runtime
