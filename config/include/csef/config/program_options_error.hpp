// The message of a Boost.Program_options error, safe for any input.
//
// Boost 1.74 formats its messages on demand in what(), replacing placeholders such as
// %invalid_line% or %canonical_option% in a template by the offending text, each "until none
// is left". When that text itself contains the placeholder (a config line "%invalid_line%",
// an argument "--%canonical_option%"), what() never returns: the tool hung on such input.
// Every message of ours that quotes Boost's therefore goes through program_options_message.
#pragma once

#include <string>

namespace boost::program_options {
class error;
}

namespace csef::config {

/// e.what(), with each quoted user text cut to 64 bytes plus "..." (never inside a UTF-8
/// character), its control bytes written as \t, \n, \r or \xNN (printable_for_error) and
/// every '%' as "%25" (so that no placeholder can appear in it). Never blocks.
std::string program_options_message(const boost::program_options::error& e);

}  // namespace csef::config
