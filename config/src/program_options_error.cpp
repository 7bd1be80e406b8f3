#include "csef/config/program_options_error.hpp"

#include <boost/program_options/errors.hpp>

#include "csef/config/text_file.hpp"

namespace csef::config {
namespace po = boost::program_options;
namespace {

// '%' -> "%25": a placeholder is '%' followed by a letter, which "%25" never is.
std::string escape_percent(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '%') {
      out += "%25";
    } else {
      out += c;
    }
  }
  return out;
}

// A copy of the error whose substitutions (the user's text: option names, tokens, lines,
// values) are cut, made printable and escaped; Boost's templates and defaults stay.
class EscapedError : public po::error_with_option_name {
 public:
  explicit EscapedError(const po::error_with_option_name& e) : po::error_with_option_name(e) {
    for (auto& entry : m_substitutions) {
      constexpr std::size_t kShown = 64;
      const std::string_view text = entry.second;
      const std::size_t n = cut_for_error(text, kShown);
      std::string shown = escape_percent(printable_for_error(text.substr(0, n)));
      if (n < text.size()) shown += "...";
      entry.second = std::move(shown);
    }
  }
};

}  // namespace

std::string program_options_message(const po::error& e) {
  if (const auto* named = dynamic_cast<const po::error_with_option_name*>(&e)) {
    return EscapedError(*named).what();
  }
  return e.what();  // no placeholders: a fixed text
}

}  // namespace csef::config
