// to_runtime_grid for a baked field (baked_grid.hpp): the same AnyGrid::create call that
// formats::to_runtime_grid makes on the field's file image.
#include "csef/baker/baked_grid.hpp"

#include <exception>
#include <string>
#include <vector>

namespace csef::baker {

Result<runtime::AnyGrid> to_runtime_grid(const BakedField& field) {
  try {
    return runtime::AnyGrid::create(field.grid.axes, field.values, field.gradients);
  } catch (const std::exception& e) {
    return make_error(std::string("cannot build the runtime grid: ") + e.what());
  }
}

}  // namespace csef::baker
