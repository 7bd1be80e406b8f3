// The tool parses its arguments and query files with the configs' strict number parsing
// (csef/config/parse.hpp), under the names the subcommands use.
#pragma once

#include "csef/config/parse.hpp"

namespace csef::cli {
using config::parse_bool;
using config::parse_bytes;
using config::parse_coordinate_list;
using config::parse_integer;
using config::parse_integer_list;
using config::parse_real;
using config::parse_real_list;
using config::trim;
}  // namespace csef::cli
