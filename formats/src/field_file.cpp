// FieldFile accessors.
#include "csef/formats/field_file.hpp"

#include <cstdint>
#include <limits>

namespace csef::formats {

std::size_t FieldFile::node_count() const noexcept {
  if (axes.empty()) return 0;
  std::size_t n = 1;
  for (const AxisInfo& a : axes) {
    if (a.axis.count <= 0) return 0;
    const auto c = static_cast<std::size_t>(a.axis.count);
    // Saturate: a wrapped product could make a huge grid look small and pass a size check.
    if (n > std::numeric_limits<std::size_t>::max() / c) {
      return std::numeric_limits<std::size_t>::max();
    }
    n *= c;
  }
  return n;
}

const Attribute* FieldFile::find_attribute(const std::string& name) const noexcept {
  for (const Attribute& a : attributes) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

const Layer* FieldFile::find_layer(const std::string& name) const noexcept {
  if (value.name == name) return &value;
  if (gradient && gradient->name == name) return &*gradient;
  for (const Layer& l : extra_layers) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

}  // namespace csef::formats
