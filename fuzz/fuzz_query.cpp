// The query line parser (csef query's input) and the number parsers behind every option.
#include <cstdint>
#include <string_view>

#include "csef/config/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)csef::config::parse_coordinate_list(text);
  (void)csef::config::parse_real_list(text);
  (void)csef::config::parse_integer_list(text, -1000, 1000);
  (void)csef::config::parse_bytes(text);
  return 0;
}
