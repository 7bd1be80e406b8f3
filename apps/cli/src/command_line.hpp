// Shared option parsing for the subcommands: Boost.Program_options errors become one line
// "csef <command>: <what>", and --help prints the command's usage.
#pragma once

#include <ostream>
#include <string>

#include <boost/program_options.hpp>

#include "csef/cli/commands.hpp"
#include "csef/config/bake_config.hpp"
#include "csef/config/parse.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::cli {

// The configs' strict number parsing and the bake config reader (csef::config), under the
// names the subcommands use.
using BakeConfig = baker::BakeJob;
using config::load_bake_config;
using config::parse_bool;
using config::parse_bytes;
using config::parse_coordinate_list;
using config::parse_integer;
using config::parse_integer_list;
using config::parse_real;
using config::parse_real_list;
using config::trim;

struct ParsedCommand {
  boost::program_options::variables_map vm;
  bool help = false;
  bool ok = false;
};

/// Parses args against `desc` (+ positionals), adding --help. On error prints
/// "csef <name>: <message>" to err and returns ok = false.
ParsedCommand parse_command(const std::string& name, const Args& args,
                            boost::program_options::options_description desc,
                            const boost::program_options::positional_options_description& pos,
                            const std::string& usage, std::ostream& out, std::ostream& err);

/// formats::read_field, then metadata::check_file: every command that reads a field file
/// reads it through here, so a file whose metadata makes no sense is refused by all of them
/// alike. Errors are "<path>: <what>".
Result<formats::FieldFile> load_field(const std::string& path);

}  // namespace csef::cli
