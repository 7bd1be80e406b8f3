// ModelParameters: what a kinematic model needs to be rebuilt besides its joint limits
// (segment lengths, side, ...), as named values. fields/ has no I/O: the file-metadata
// schema (csef/metadata/attributes.hpp) stores each entry as a root attribute of the same
// name, so the names here are attribute names and follow their rules ([A-Za-z_][A-Za-z0-9_]*).
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::fields {

using ParameterValue = std::variant<double, std::string, std::vector<double>>;

struct ModelParameter {
  std::string name;
  ParameterValue value;
};

using ModelParameters = std::vector<ModelParameter>;

/// The numbers of parameter `name` (a scalar is one number). Errors name it as the file
/// attribute it is stored in: "attribute 'x' is missing", "attribute 'x' is not numeric".
Result<std::vector<double>> parameter_numbers(const ModelParameters& p, std::string_view name);
/// The text of parameter `name`; errors as parameter_numbers.
Result<std::string> parameter_string(const ModelParameters& p, std::string_view name);

}  // namespace csef::fields
