#include "csef/config/parse.hpp"

#include "csef/config/text_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace csef::config {
namespace {

// Cut to a short prefix: an error must never echo a huge input line.
std::string quoted(std::string_view t) { return quote_for_error(std::string(t)); }

// Strict std::from_chars on the whole of `t`.
bool whole_double(std::string_view t, double& out) {
  if (t.empty()) return false;
  if (t.front() == '+') t.remove_prefix(1);
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && p == t.data() + t.size();
}

std::vector<std::string_view> split_commas(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(trim(text.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return parts;
}

}  // namespace

std::string_view trim(std::string_view t) noexcept {
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.remove_suffix(1);
  return t;
}

Result<double> parse_real(std::string_view text) {
  const std::string_view t = trim(text);
  double v = 0.0;
  if (whole_double(t, v)) {
    if (!std::isfinite(v)) return make_error(quoted(t) + " is not a finite number");
    return v;
  }
  // [sign][factor][*| ]pi[/divisor]
  const std::size_t pi = t.find("pi");
  if (pi == std::string_view::npos) return make_error(quoted(t) + " is not a number");
  std::string_view head = trim(t.substr(0, pi));
  std::string_view tail = trim(t.substr(pi + 2));
  double sign = 1.0;
  if (!head.empty() && (head.front() == '-' || head.front() == '+')) {
    sign = head.front() == '-' ? -1.0 : 1.0;
    head = trim(head.substr(1));
  }
  if (!head.empty() && head.back() == '*') head = trim(head.substr(0, head.size() - 1));
  double factor = 1.0, divisor = 1.0;
  if (!head.empty() && (!whole_double(head, factor) || head.front() == '-'))
    return make_error(quoted(t) + " is not a number");
  if (!tail.empty()) {
    if (tail.front() != '/' || !whole_double(trim(tail.substr(1)), divisor) || divisor == 0.0)
      return make_error(quoted(t) + " is not a number");
  }
  v = sign * factor * std::numbers::pi / divisor;
  if (!std::isfinite(v)) return make_error(quoted(t) + " is not a finite number");
  return v;
}

Result<std::vector<double>> parse_real_list(std::string_view text) {
  std::vector<double> out;
  for (std::string_view part : split_commas(text)) {
    if (part.empty()) return make_error(quoted(trim(text)) + " has an empty entry");
    Result<double> v = parse_real(part);
    if (!v) return make_error(v.error());
    out.push_back(v.value());
  }
  return out;
}

Result<std::vector<double>> parse_coordinate_list(std::string_view text) {
  std::vector<double> out;
  for (std::string_view part : split_commas(text)) {
    if (part.empty()) return make_error(quoted(trim(text)) + " has an empty entry");
    double v = 0.0;
    if (whole_double(part, v)) {  // from_chars accepts nan and inf
      out.push_back(v);
      continue;
    }
    Result<double> r = parse_real(part);
    if (!r) return make_error(r.error());
    out.push_back(r.value());
  }
  return out;
}

Result<long long> parse_integer(std::string_view text, long long lo, long long hi) {
  const std::string_view t = trim(text);
  long long v = 0;
  std::string_view digits = t;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  const auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (digits.empty() || ec != std::errc() || p != digits.data() + digits.size())
    return make_error(quoted(t) + " is not a whole number");
  if (v < lo || v > hi)
    return make_error(quoted(t) + " is out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
  return v;
}

Result<std::vector<int>> parse_integer_list(std::string_view text, int lo, int hi) {
  std::vector<int> out;
  for (std::string_view part : split_commas(text)) {
    if (part.empty()) return make_error(quoted(trim(text)) + " has an empty entry");
    Result<long long> v = parse_integer(part, lo, hi);
    if (!v) return make_error(v.error());
    out.push_back(static_cast<int>(v.value()));
  }
  return out;
}

Result<bool> parse_bool(std::string_view text) {
  std::string t(trim(text));
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "true" || t == "yes" || t == "on" || t == "1") return true;
  if (t == "false" || t == "no" || t == "off" || t == "0") return false;
  return make_error(quoted(t) + " is not true or false");
}

Result<unsigned long long> parse_bytes(std::string_view text) {
  const std::string_view t = trim(text);
  std::size_t split = 0;
  while (split < t.size() && (std::isdigit(static_cast<unsigned char>(t[split])) || t[split] == '.'))
    ++split;
  double number = 0.0;
  if (!whole_double(t.substr(0, split), number) || number < 0)
    return make_error(quoted(t) + " is not a byte count");
  std::string suffix(trim(t.substr(split)));
  std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                 [](unsigned char c) { return std::toupper(c); });
  double scale = 1.0;
  if (suffix.empty() || suffix == "B") scale = 1.0;
  else if (suffix == "K" || suffix == "KB" || suffix == "KIB") scale = 1024.0;
  else if (suffix == "M" || suffix == "MB" || suffix == "MIB") scale = 1024.0 * 1024.0;
  else if (suffix == "G" || suffix == "GB" || suffix == "GIB") scale = 1024.0 * 1024.0 * 1024.0;
  else if (suffix == "T" || suffix == "TB" || suffix == "TIB") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  else return make_error(quoted(t) + " has an unknown unit (use K, M, G or T)");
  const double bytes = number * scale;
  if (bytes > 1.8e19) return make_error(quoted(t) + " is too large");
  return static_cast<unsigned long long>(bytes);
}

}  // namespace csef::config
