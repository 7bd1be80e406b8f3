// to_runtime_grid: the bridge from a loaded file to the real-time grid.
#include <exception>

#include "csef/formats/hdf5_io.hpp"
#include "csef/runtime/grid.hpp"

namespace csef::formats {

Result<runtime::AnyGrid> to_runtime_grid(const FieldFile& field) {
  try {
    if (field.value.components != 1) {
      return make_error("layer 'value' has " + std::to_string(field.value.components) +
                        " components, expected 1");
    }
    std::vector<runtime::Axis> axes;
    axes.reserve(field.axes.size());
    for (const AxisInfo& a : field.axes) axes.push_back(a.axis);
    std::vector<float> gradients;
    if (field.gradient) {
      if (field.gradient->components != static_cast<int>(field.axes.size())) {
        return make_error("layer 'gradient' has " + std::to_string(field.gradient->components) +
                          " components, expected " + std::to_string(field.axes.size()));
      }
      gradients = field.gradient->data;
    }
    // AnyGrid::create checks the rest (axis validity, sizes, finiteness) with the runtime's
    // own messages.
    return runtime::AnyGrid::create(axes, field.value.data, std::move(gradients));
  } catch (const std::exception& e) {
    return make_error(std::string("cannot build the runtime grid: ") + e.what());
  }
}

}  // namespace csef::formats
