#include "csef/config/key_spec.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "csef/config/parse.hpp"
#include "csef/config/text_file.hpp"

namespace csef::config {
namespace key_spec_detail {

// Whole numbers in full ("1000000", "4611686018427387904"), others as %g ("0.0001", "0.05").
std::string number_text(double v, bool integer) {
  if (integer || (v == std::floor(v) && std::fabs(v) < 1e18))
    return std::to_string(static_cast<long long>(v));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Why `text` is not a number: "not a finite number" for nan and inf, else "not a number".
std::string unreadable(std::string_view text) {
  const std::string_view t = trim(text);
  std::string_view digits = t;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double v = 0.0;
  const auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (!digits.empty() && ec == std::errc() && p == digits.data() + digits.size() &&
      !std::isfinite(v))
    return "not a finite number";
  return "not a number";
}

bool is_integer_type(KeyType t) { return t == KeyType::Integer || t == KeyType::IntegerList; }

std::vector<std::string_view> entries(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(
        trim(text.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return parts;
}

// One number checked against the range; `entry` (1-based, 0 for a scalar) prefixes the error.
// `integer`: a whole number is asked for (check_integer, check_integer_list).
Result<double> check_one(const KeySpec& spec, std::string_view text, std::size_t entry,
                         bool integer) {
  const std::string range = "must be in " + range_text(spec);
  const std::string what = entry == 0 ? "" : "entry " + std::to_string(entry) + " ";
  if (trim(text).empty() && entry > 0) return make_error(what + "is empty; " + range);
  double v = 0.0;
  if (integer) {
    Result<long long> i = parse_integer(text, -(1ll << 62), 1ll << 62);
    if (!i) {
      const bool real = parse_real(text).ok();
      return make_error(what + (entry == 0 ? "" : "is ") +
                        (real ? "not a whole number; " : unreadable(text) + "; ") + range);
    }
    v = static_cast<double>(*i);
  } else {
    Result<double> r = parse_real(text);
    if (!r) return make_error(what + (entry == 0 ? "" : "is ") + unreadable(text) + "; " + range);
    v = *r;
  }
  if (!in_range(spec, v)) return make_error(what + range);
  return v == 0.0 ? 0.0 : v;  // -0 is 0
}

}  // namespace key_spec_detail

namespace kd = key_spec_detail;

std::string range_text(const KeySpec& spec) {
  const bool integer = kd::is_integer_type(spec.type);
  std::string s = std::string(spec.lo_open ? "(" : "[") + kd::number_text(spec.lo, integer) + ", " +
                  kd::number_text(spec.hi, integer) + (spec.hi_open ? ")" : "]");
  if (!spec.unit.empty()) s += " " + std::string(spec.unit);
  if (spec.has_sentinel)
    s += ", or " + kd::number_text(spec.sentinel, integer) + " (" +
         std::string(spec.sentinel_meaning) + ")";
  return s;
}

bool in_range(const KeySpec& spec, double v) noexcept {
  if (!std::isfinite(v)) return false;
  if (spec.has_sentinel && v == spec.sentinel) return true;
  const bool above = spec.lo_open ? v > spec.lo : v >= spec.lo;
  const bool below = spec.hi_open ? v < spec.hi : v <= spec.hi;
  return above && below;
}

const KeySpec* find_key_spec(std::span<const KeySpec> table, std::string_view key) noexcept {
  for (const KeySpec& s : table) {
    const std::string_view pattern = s.key;
    const std::size_t star = pattern.find('*');
    if (star == std::string_view::npos) {
      if (pattern == key) return &s;
      continue;
    }
    // "kind.*.name": the key starts with "kind.", ends with ".name", and has a NAME between.
    const std::string_view head = pattern.substr(0, star), tail = pattern.substr(star + 1);
    if (key.size() > head.size() + tail.size() && key.substr(0, head.size()) == head &&
        key.substr(key.size() - tail.size()) == tail) {
      const std::string_view name = key.substr(head.size(), key.size() - head.size() - tail.size());
      if (name.find('.') == std::string_view::npos) return &s;
    }
  }
  return nullptr;
}

const KeySpec& key_spec_or_refusal(std::span<const KeySpec> table, std::string_view key) noexcept {
  static constexpr KeySpec kRefuseAll = closed("", KeyType::Real, 1.0, 0.0, "");  // [1, 0]: empty
  const KeySpec* s = find_key_spec(table, key);
  return s != nullptr ? *s : kRefuseAll;
}

Result<double> check_real(const KeySpec& spec, std::string_view text) {
  return kd::check_one(spec, text, 0, false);
}

Result<long long> check_integer(const KeySpec& spec, std::string_view text) {
  Result<double> v = kd::check_one(spec, text, 0, true);
  if (!v) return make_error(v.error());
  return static_cast<long long>(*v);
}

Result<std::vector<double>> check_real_list(const KeySpec& spec, std::string_view text) {
  std::vector<double> out;
  std::size_t entry = 0;
  const std::vector<std::string_view> parts = kd::entries(text);
  for (std::string_view part : parts) {
    // A one-entry list reads as a scalar ("must be in ...", no "entry 1").
    Result<double> v = kd::check_one(spec, part, parts.size() == 1 ? 0 : ++entry, false);
    if (!v) return make_error(v.error());
    out.push_back(*v);
  }
  return out;
}

Result<std::vector<int>> check_integer_list(const KeySpec& spec, std::string_view text) {
  std::vector<int> out;
  std::size_t entry = 0;
  const std::vector<std::string_view> parts = kd::entries(text);
  for (std::string_view part : parts) {
    Result<double> v = kd::check_one(spec, part, parts.size() == 1 ? 0 : ++entry, true);
    if (!v) return make_error(v.error());
    out.push_back(static_cast<int>(*v));
  }
  return out;
}

Error key_error(const std::string& path, const std::string& key, std::string_view value,
                const std::string& why) {
  return make_error(path + ": " + key + " = " + quote_for_error(std::string(trim(value))) + ": " +
                    why);
}

namespace key_spec_tables {

using enum KeyType;
constexpr double kJoint = 10.0;  // rad: joint angles within about 1.6 turns either way

// docs/configs.md, "Bake configs": one row per key there.
const KeySpec kBakeKeys[] = {
    closed("subject.height", Real, 0.5, 2.5, "m"),
    closed("subject.upper_arm", Real, 0.05, 1.0, "m"),
    closed("subject.forearm", Real, 0.05, 1.0, "m"),
    closed("subject.lower", RealList, -kJoint, kJoint, "rad"),
    closed("subject.upper", RealList, -kJoint, kJoint, "rad"),
    closed("task.q_opt", RealList, -kJoint, kJoint, "rad"),
    closed("task.epsilon", Real, 0.0, 100.0, "rad"),
    open_lo(closed("task.weights", RealList, 0.0, 1000.0, "")),
    closed("task.box_lower", RealList, -kJoint, kJoint, "rad"),
    closed("task.box_upper", RealList, -kJoint, kJoint, "rad"),
    open_lo(open_hi(closed("task.tau", Real, 1.0, 7.0, ""))),
    closed("task.targets", RealList, -100.0, 100.0, "m"),
    closed("task.p0", RealList, -100.0, 100.0, "m"),
    open_hi(closed("assessor.abduction_threshold_deg", Real, 0.0, 90.0, "deg")),
    with_sentinel(closed("assessor.shoulder_half_width", Real, 0.05, 0.5, "m"), -1.0,
                  "from the subject's height"),
    with_sentinel(closed("assessor.side_threshold", Real, 0.0, 0.5, "m"), -1.0,
                  "from the subject's height"),
    closed("assessor.wrist", Integer, 1, 4, ""),
    closed("assessor.wrist_twist", Integer, 1, 2, ""),
    closed("assessor.muscle_use", Integer, 0, 1, ""),
    closed("assessor.force", Integer, 0, 3, ""),
    closed("assessor.neck", Integer, 1, 6, ""),
    closed("assessor.trunk", Integer, 1, 6, ""),
    closed("assessor.legs", Integer, 1, 2, ""),
    closed("grid.points", IntegerList, 2, 1 << 20, ""),
    closed("grid.spacing", Real, 1e-4, 1.0, "m"),
    closed("output.quantize_error", Real, 0.0, 10.0, ""),
};

}  // namespace key_spec_tables

std::span<const KeySpec> bake_config_key_specs() noexcept { return key_spec_tables::kBakeKeys; }

}  // namespace csef::config
