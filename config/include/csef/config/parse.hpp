// Strict text-to-number parsing for bake configs, the tool's arguments and query files.
// Every failure is a message naming what was wrong, never an exception or a silently
// truncated number.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::config {

/// A finite real: a plain decimal ("0.5", "-1e-3") or a multiple of pi ("pi/4", "-pi/3",
/// "17pi/18", "17*pi/18", "2 pi"). Whitespace around it is ignored.
Result<double> parse_real(std::string_view text);

/// Comma-separated reals (each as parse_real). Empty entries are errors.
Result<std::vector<double>> parse_real_list(std::string_view text);

/// Comma-separated query coordinates: as parse_real_list, but "nan", "inf" and "-inf" are
/// accepted (the runtime answers them with Status::InvalidInput, and users may test that).
Result<std::vector<double>> parse_coordinate_list(std::string_view text);

/// A whole number in [lo, hi].
Result<long long> parse_integer(std::string_view text, long long lo, long long hi);

/// Comma-separated whole numbers in [lo, hi].
Result<std::vector<int>> parse_integer_list(std::string_view text, int lo, int hi);

/// "true/false/yes/no/on/off/1/0" (case-insensitive).
Result<bool> parse_bool(std::string_view text);

/// A byte count with an optional suffix: "1000", "512M", "4G", "4GiB", "2.5GB".
Result<unsigned long long> parse_bytes(std::string_view text);

/// Trims ASCII whitespace at both ends.
std::string_view trim(std::string_view text) noexcept;

}  // namespace csef::config
