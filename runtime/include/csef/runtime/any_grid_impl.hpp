// Template definition of AnyGrid::as<D>() (included at the end of any_grid.hpp).
#pragma once

#include "csef/runtime/any_grid.hpp"

namespace csef::runtime {

template <int D>
const Grid<D>* AnyGrid::as() const noexcept {
  static_assert(D >= 1 && D <= kMaxDim, "csef grids have 1 to 7 dimensions");
  // dim_ is set together with grid_ at create(), so the cast names the stored type.
  return dim_ == D ? static_cast<const Grid<D>*>(grid_.get()) : nullptr;
}

}  // namespace csef::runtime
