// The text scanning both recording readers share (internal): trimming, quoting a bad field
// for a one-line error, strict finite numbers, case-blind keywords.
#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>

namespace csef::motion::text {

/// `s` without leading and trailing blanks (space, tab, CR, LF, VT, FF).
inline std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// `s` in single quotes, at most 40 bytes of it ("..." after), non-printing bytes as '?': a
/// bad field quoted in an error keeps it one short line whatever the input.
inline std::string quoted(std::string_view s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < 40; ++i)
    out += std::isprint(static_cast<unsigned char>(s[i])) ? s[i] : '?';
  if (s.size() > 40) out += "...";
  return out + "'";
}

/// True when all of `s` is one finite number (a leading '+' allowed), stored in `out`.
inline bool parse_finite(std::string_view s, double& out) noexcept {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

/// ASCII case-blind equality.
inline bool iequals(std::string_view a, std::string_view b) noexcept {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace csef::motion::text
