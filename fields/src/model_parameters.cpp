#include "csef/fields/model_parameters.hpp"

namespace csef::fields {
namespace {

const ParameterValue* find(const ModelParameters& p, std::string_view name) noexcept {
  for (const ModelParameter& e : p)
    if (e.name == name) return &e.value;
  return nullptr;
}

}  // namespace

Result<std::vector<double>> parameter_numbers(const ModelParameters& p, std::string_view name) {
  const ParameterValue* v = find(p, name);
  if (!v) return make_error("attribute '" + std::string(name) + "' is missing");
  if (const auto* d = std::get_if<double>(v)) return std::vector<double>{*d};
  if (const auto* a = std::get_if<std::vector<double>>(v)) return *a;
  return make_error("attribute '" + std::string(name) + "' is not numeric");
}

Result<std::string> parameter_string(const ModelParameters& p, std::string_view name) {
  const ParameterValue* v = find(p, name);
  if (!v) return make_error("attribute '" + std::string(name) + "' is missing");
  if (const auto* s = std::get_if<std::string>(v)) return *s;
  return make_error("attribute '" + std::string(name) + "' is not a string");
}

}  // namespace csef::fields
