// Number formatting for the OctoMap code's messages and header comments.
#pragma once

#include <charconv>
#include <string>
#include <system_error>

namespace csef::formats::detail {

/// Shortest text that reads back as exactly `v` (so messages show the value passed in and
/// header comments round-trip).
inline std::string octo_fmt(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

/// As above for a float (shortest float text, e.g. "0.1" rather than "0.100000001").
inline std::string octo_fmt(float v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

/// 6 significant digits, for derived quantities in messages (limits, offsets) where the
/// shortest exact text would show rounding noise such as 0.009999999999990905.
inline std::string octo_fmt6(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

}  // namespace csef::formats::detail
