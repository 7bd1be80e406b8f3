#include "csef/fields/rula_options.hpp"

#include <cmath>
#include <string>

namespace csef::fields {
namespace {

bool in(int v, int lo, int hi) noexcept { return v >= lo && v <= hi; }

Error bad(const char* name, const std::string& value, const char* range) {
  return make_error(std::string("RULA option ") + name + " = " + value + ": must be " + range);
}

}  // namespace

Result<void> validate(const RulaOptions& o) {
  if (!(o.abduction_threshold_deg >= 0.0 && o.abduction_threshold_deg < 90.0))
    return bad("abduction_threshold_deg", std::to_string(o.abduction_threshold_deg), "in [0, 90)");
  // Negative means "derive from the model"; zero or a non-finite value is an error.
  if (!std::isfinite(o.shoulder_half_width_m) || o.shoulder_half_width_m == 0.0)
    return bad("shoulder_half_width_m", std::to_string(o.shoulder_half_width_m),
               "> 0 (or negative for the default)");
  if (!std::isfinite(o.side_threshold_m))
    return bad("side_threshold_m", std::to_string(o.side_threshold_m), "finite");
  if (!in(o.wrist, 1, 4)) return bad("wrist", std::to_string(o.wrist), "1-4");
  if (!in(o.wrist_twist, 1, 2)) return bad("wrist_twist", std::to_string(o.wrist_twist), "1-2");
  if (!in(o.muscle_use_a, 0, 1))
    return bad("muscle_use_a", std::to_string(o.muscle_use_a), "0 or 1");
  if (!in(o.force_a, 0, 3)) return bad("force_a", std::to_string(o.force_a), "0-3");
  if (!in(o.neck, 1, 6)) return bad("neck", std::to_string(o.neck), "1-6");
  if (!in(o.trunk, 1, 6)) return bad("trunk", std::to_string(o.trunk), "1-6");
  if (!in(o.legs, 1, 2)) return bad("legs", std::to_string(o.legs), "1-2");
  if (!in(o.muscle_use_b, 0, 1))
    return bad("muscle_use_b", std::to_string(o.muscle_use_b), "0 or 1");
  if (!in(o.force_b, 0, 3)) return bad("force_b", std::to_string(o.force_b), "0-3");
  return {};
}

}  // namespace csef::fields
