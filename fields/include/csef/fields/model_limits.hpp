// Joint-limit helpers for the models (public, for a model written outside fields/ too).
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "csef/fields/model_info.hpp"
#include "csef/fields/subject.hpp"
#include "csef/runtime/result.hpp"

namespace csef::fields {

/// Replaces info's limits by the subject's where it has them; errors name the joint.
inline Result<void> apply_subject_limits(const Subject& s, ModelInfo& info) {
  for (const auto* limit : {&s.lower, &s.upper})
    if (*limit && limit->value().size() != info.dof)
      return make_error("subject joint limits: " + std::to_string(limit->value().size()) +
                        " entries, model " + info.name + " has " + std::to_string(info.dof) +
                        " joints");
  if (s.lower) info.lower = *s.lower;
  if (s.upper) info.upper = *s.upper;
  for (int i = 0; i < info.dof; ++i)
    if (!(info.lower[i] < info.upper[i]))
      return make_error("subject joint limits: joint " + std::to_string(i + 1) +
                        " needs lower < upper");
  return {};
}

/// Finite limits with lower < upper on every joint.
inline Result<void> validate_limits(const ModelInfo& info) {
  if (info.lower.size() != info.dof || info.upper.size() != info.dof)
    return make_error(info.name + ": joint limits need " + std::to_string(info.dof) + " entries");
  for (int i = 0; i < info.dof; ++i)
    if (!std::isfinite(info.lower[i]) || !std::isfinite(info.upper[i]) ||
        !(info.lower[i] < info.upper[i]))
      return make_error(info.name + ": q" + std::to_string(i + 1) +
                        " limits must be finite with lower < upper");
  return {};
}

/// Succeeds when lower <= q <= upper on every joint (Omega_0, rad); else fails with one line
/// naming the first joint outside its limits, e.g. "start posture q0: joint 2 (q2) = 3.5 rad is
/// outside its limits [-3.1, 3.1] rad". `q` is indexable with info.dof entries. The planners
/// reject such a start rather than clamp it (a plan that silently started elsewhere would not
/// begin where the human is), and `csef score` refuses to grade such a posture.
template <class Joints>
Result<void> check_within_limits(const ModelInfo& info, const Joints& q, const char* what) {
  for (int j = 0; j < info.dof; ++j) {
    if (q[j] >= info.lower[j] && q[j] <= info.upper[j]) continue;
    std::ostringstream s;
    s << what << ": joint " << j + 1;
    if (static_cast<std::size_t>(j) < info.joint_names.size())
      s << " (" << info.joint_names[j] << ')';
    s << " = " << q[j] << " rad is outside its limits [" << info.lower[j] << ", " << info.upper[j]
      << "] rad";
    return make_error(s.str());
  }
  return {};
}

}  // namespace csef::fields
