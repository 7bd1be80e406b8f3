#include "csef/config/text_file.hpp"

#include "csef/config/program_options_error.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

#include <boost/program_options.hpp>

#include "csef/formats/input_file.hpp"

namespace csef::config {

Result<std::string> read_config_text(const std::string& path) {
  if (Result<void> ok = formats::check_regular_file(path); !ok) return make_error(ok.error());
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path + ": cannot open config file");
  // Read one byte past the limit: the file may grow between the check and the read.
  std::string text;
  text.resize(kMaxConfigBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigBytes)
    return make_error(path + ": more than " + std::to_string(kMaxConfigBytes) +
                      " bytes; a config file is at most " + std::to_string(kMaxConfigBytes));
  std::size_t line = 1, start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != '\n') continue;
    if (i - start > kMaxConfigLine)
      return make_error(path + " line " + std::to_string(line) + ": " + std::to_string(i - start) +
                        " characters; config lines are at most " + std::to_string(kMaxConfigLine));
    ++line;
    start = i + 1;
  }
  return text;
}

Result<std::vector<std::pair<std::string, std::string>>> read_config_entries(
    const std::string& path) {
  namespace po = boost::program_options;
  Result<std::string> text = read_config_text(path);
  if (!text) return make_error(text.error());
  std::istringstream in(text.value());
  std::vector<std::pair<std::string, std::string>> entries;
  try {
    po::options_description none;
    const po::parsed_options parsed = po::parse_config_file(in, none, /*allow_unregistered=*/true);
    for (const po::option& o : parsed.options)
      entries.emplace_back(o.string_key, o.value.empty() ? std::string() : o.value.front());
  } catch (const po::error& e) {
    return make_error(path + ": " + program_options_message(e));
  }
  return entries;
}

std::string quote_for_error(const std::string& text) {
  constexpr std::size_t kShown = 64;
  if (text.size() <= kShown) return "'" + text + "'";
  return "'" + text.substr(0, kShown) + "...' (" + std::to_string(text.size()) + " characters)";
}

}  // namespace csef::config
