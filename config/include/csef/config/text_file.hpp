// Reading a config file whole, with the limits that keep a wrong path from hanging or
// exhausting the tool: a FIFO, a device (/dev/zero) or a huge file is refused by name.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::config {

/// Largest config file read (bytes): configs are a few hundred lines.
inline constexpr std::size_t kMaxConfigBytes = 1 << 20;
/// Longest config line (characters).
inline constexpr std::size_t kMaxConfigLine = 4096;

/// The whole text of the config file `path`. Errors, one line each: "<path>: no such file",
/// "<path>: is a FIFO, not a regular file" (directory, device, socket alike), "<path>:
/// cannot open config file", "<path>: N bytes; a config file is at most 1048576", "<path>
/// line L: N characters; config lines are at most 4096".
Result<std::string> read_config_text(const std::string& path);

/// The `key = value` entries of the INI config file `path` in file order, keys as
/// "section.name" (read by read_config_text, so with its limits and errors; a syntax error is
/// "<path>: <what>"). The keys are not checked: the caller knows which are valid.
Result<std::vector<std::pair<std::string, std::string>>> read_config_entries(
    const std::string& path);

/// `text` between single quotes, cut to its first 64 bytes (never inside a UTF-8 character)
/// plus "... (N bytes)" when longer, and made printable (printable_for_error), so that an
/// error is one readable line whatever the input.
std::string quote_for_error(const std::string& text);

/// `text` with every control byte (below 0x20, and 0x7f) written as \t, \n, \r or \xNN;
/// every other byte (UTF-8 included) as it is. An error that echoes user text then cannot
/// break its line, ring the terminal or move the cursor.
std::string printable_for_error(std::string_view text);

/// The length of `text`'s first `max` bytes, less the bytes of a UTF-8 character that the
/// cut would split.
std::size_t cut_for_error(std::string_view text, std::size_t max);

}  // namespace csef::config
