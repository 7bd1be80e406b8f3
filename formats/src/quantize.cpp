// The optional lossy mode of write_field: float quantisation to a stated absolute error.
// Each value is rounded to the nearest multiple of s = 2^floor(log2(2 e)), the largest power
// of two not above 2 e, so |stored - given| <= s / 2 <= e; the low mantissa bits of the
// stored floats are then zero and shuffle + deflate compress them much further. The result is
// an ordinary float layer: readers need nothing new, and the layer checksum covers the
// stored (quantised) data. Gradient component k is rounded to e / h_k, so its contribution
// h_k psi g_k to the Hermite interpolant errs by no more than the values do (docs/formats.md).
#include "quantize.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace csef::formats::detail {
namespace {

// Rounds every `components`-th float starting at `component` to a multiple of the power of
// two step for bound e. Exact in double: x / s is a scaling by a power of two, and the
// rounded multiple of s is a float again (when |x / s| >= 2^24 x already is such a multiple).
void quantize_strided(std::vector<float>& data, std::size_t component, std::size_t components,
                      double e) {
  const double s = std::exp2(std::floor(std::log2(2.0 * e)));
  for (std::size_t i = component; i < data.size(); i += components) {
    data[i] = static_cast<float>(std::nearbyint(static_cast<double>(data[i]) / s) * s);
  }
}

}  // namespace

Result<FieldFile> quantize_field(const FieldFile& field, double error) {
  if (!(std::isfinite(error) && error > 0.0)) {
    return make_error("quantize_error " + std::to_string(error) + " is not a positive number");
  }
  FieldFile out = field;
  quantize_strided(out.value.data, 0, 1, error);
  if (out.gradient) {
    const std::size_t d = out.axes.size();
    for (std::size_t k = 0; k < d; ++k) {
      quantize_strided(out.gradient->data, k, d, error / out.axes[k].axis.spacing());
    }
  }
  // Recorded so a reader knows the bound; replaces the record of an earlier quantisation
  // (the data of such a file are quantised to that bound already, and now to this one).
  out.attributes.erase(
      std::remove_if(out.attributes.begin(), out.attributes.end(),
                     [](const Attribute& a) { return a.name == schema::kQuantizeErrorAttr; }),
      out.attributes.end());
  out.attributes.push_back({std::string(schema::kQuantizeErrorAttr), error});
  return out;
}

}  // namespace csef::formats::detail
