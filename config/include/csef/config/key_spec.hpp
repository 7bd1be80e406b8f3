// The documented range of every numeric config key (docs/configs.md has one table per config
// kind), as data: each config kind's reader checks its numbers through one generic check
// against its table, so that every out-of-range, non-finite or unreadable number is the same
// one line ("<path>: <key> = '<value>': must be in [lo, hi] <unit>"), and the tests and the
// docs walk the same tables the readers use.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::config {

/// What a numeric key holds: one number or a comma-separated list of them (each entry in the
/// range; how many entries is the reader's rule, e.g. one per joint).
enum class KeyType { Integer, Real, IntegerList, RealList };

/// One numeric key and its range.
struct KeySpec {
  /// "section.name"; a named section's NAME is "*": "subject.*.body_mass".
  std::string_view key;
  KeyType type = KeyType::Real;
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;  ///< (lo, ...: lo itself is outside
  std::string_view unit;                  ///< "m", "rad", "s", ...; "" for a plain number
  /// A single value outside [lo, hi] that is accepted and means something else
  /// (sentinel_meaning), e.g. -1 for "from the subject's height"; has_sentinel false: none.
  bool has_sentinel = false;
  double sentinel = 0.0;
  std::string_view sentinel_meaning;
};

/// A key of range [lo, hi] (closed at both ends); open_lo, open_hi and with_sentinel change it.
constexpr KeySpec closed(std::string_view key, KeyType type, double lo, double hi,
                         std::string_view unit) noexcept {
  KeySpec s;
  s.key = key;
  s.type = type;
  s.lo = lo;
  s.hi = hi;
  s.unit = unit;
  return s;
}
constexpr KeySpec open_lo(KeySpec s) noexcept {
  s.lo_open = true;
  return s;
}
constexpr KeySpec open_hi(KeySpec s) noexcept {
  s.hi_open = true;
  return s;
}
constexpr KeySpec with_sentinel(KeySpec s, double sentinel, std::string_view meaning) noexcept {
  s.has_sentinel = true;
  s.sentinel = sentinel;
  s.sentinel_meaning = meaning;
  return s;
}

/// The range as written in errors and docs: "[0.5, 2.5] m", "(0, 1000]", "[0.05, 0.5] m, or
/// -1 (from the subject's height)".
std::string range_text(const KeySpec& spec);

/// True for a finite v inside the range (or equal to the sentinel); -0 is 0.
bool in_range(const KeySpec& spec, double v) noexcept;

/// The spec of `key` in `table` ("subject.S1.body_mass" matches "subject.*.body_mass"), or
/// nullptr.
const KeySpec* find_key_spec(std::span<const KeySpec> table, std::string_view key) noexcept;

/// The spec of `key` in `table`, or for a key the table does not list one whose range is empty,
/// so that check_real refuses every value: a reader that asks for a key its table forgot gets
/// a refusal naming the key, never an unchecked number.
const KeySpec& key_spec_or_refusal(std::span<const KeySpec> table, std::string_view key) noexcept;

/// The text of a key of spec's type checked against its range. The error is the part of the
/// one-line message after "<key> = '<value>': ", always ending in the range: "must be in
/// [0, 100] rad", "not a number; must be in ...", "not a finite number; must be in ...",
/// "not a whole number; must be in ...", and for lists "entry 2 must be in ...", "entry 2 is
/// not a number; must be in ...", "entry 2 is empty; must be in ..." (a list of one entry
/// reads as a scalar: no "entry 1"). Numbers as
/// parse_real (decimals or multiples of pi), whole numbers as parse_integer.
Result<double> check_real(const KeySpec& spec, std::string_view text);
Result<long long> check_integer(const KeySpec& spec, std::string_view text);
Result<std::vector<double>> check_real_list(const KeySpec& spec, std::string_view text);
Result<std::vector<int>> check_integer_list(const KeySpec& spec, std::string_view text);

/// The one line of a bad key: "<path>: <key> = '<value>': <why>" (the value trimmed and cut
/// as quote_for_error does).
Error key_error(const std::string& path, const std::string& key, std::string_view value,
                const std::string& why);

/// The bake config's numeric keys (csef/config/bake_config.hpp; docs/configs.md, "Bake
/// configs").
std::span<const KeySpec> bake_config_key_specs() noexcept;

}  // namespace csef::config
