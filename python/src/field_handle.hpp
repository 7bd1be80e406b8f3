// csef.Field's C++ side: a loaded file and its runtime grid, shared with the planner
// bindings, which take a field's grid and metadata.
#pragma once

#include <memory>
#include <string>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/any_grid.hpp"

namespace csef::python {

struct FieldData {
  formats::FieldFile file;
  runtime::AnyGrid grid;
};

struct Field {
  std::string path;
  std::shared_ptr<FieldData> data;  ///< null once closed
  /// The data, or ValueError "the field is closed".
  const FieldData& open() const;
};

}  // namespace csef::python
