// csef query FILE [--points CSV]: one lookup per input line, "value,g1,...,gD,status".
#include <cstdio>
#include <fstream>
#include <istream>
#include <ostream>
#include <utility>

#include "command_line.hpp"
#include "csef/config/point_columns.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/formats/input_file.hpp"

namespace csef::cli {
namespace po = boost::program_options;

int run_query(const Args& args, std::istream& in, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("file", po::value<std::string>()->required(), "baked field (.h5)")(
      "points,p", po::value<std::string>(),
      "CSV file, one point per line (default: stdin); a header line picks the columns named after "
      "the field's axes")("interpolation,i", po::value<std::string>()->default_value("linear"),
                          "linear (n-linear, C0) or hermite (C1, needs stored gradients)");
  po::positional_options_description pos;
  pos.add("file", 1);
  ParsedCommand p = parse_command("query", args, desc, pos, "FILE.h5 [--points CSV]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;

  const std::string mode = p.vm["interpolation"].as<std::string>();
  if (mode != "linear" && mode != "hermite")
    return err << "csef query: --interpolation '" << mode << "' is not linear or hermite\n",
           kExitBadInput;
  const std::string path = p.vm["file"].as<std::string>();
  Result<formats::FieldFile> file = load_field(path);
  if (!file) return err << "csef query: " << file.error() << "\n", kExitBadInput;
  Result<runtime::AnyGrid> grid = formats::to_runtime_grid(file.value());
  if (!grid) return err << "csef query: " << path << ": " << grid.error() << "\n", kExitBadInput;
  if (mode == "hermite") {
    if (Result<void> m = grid->set_interpolation(runtime::Interpolation::CubicHermite); !m)
      return err << "csef query: " << path << ": " << m.error() << "\n", kExitBadInput;
  }

  std::ifstream points_file;
  std::string source = "stdin";
  if (p.vm.count("points")) {
    source = p.vm["points"].as<std::string>();
    // A directory opens as an empty stream (exit 0, no output), a FIFO blocks: refuse both.
    if (Result<void> ok = formats::check_regular_file(source); !ok)
      return err << "csef query: " << ok.error() << "\n", kExitBadInput;
    points_file.open(source);
    if (!points_file) return err << "csef query: " << source << ": cannot open\n", kExitBadInput;
  }
  std::istream& lines = p.vm.count("points") ? points_file : in;
  const int d = grid->dim();
  std::string line;
  std::vector<double> g(static_cast<std::size_t>(d));
  char buf[64];
  std::vector<std::string> axes;
  for (const formats::AxisInfo& a : file->axes) axes.push_back(a.name);
  std::optional<std::vector<std::size_t>> columns;  // from a header line naming the axes
  bool first = true;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (trim(line).empty() || trim(line).front() == '#') continue;
    if (std::exchange(first, false)) {
      Result<std::optional<std::vector<std::size_t>>> h = config::header_columns(line, axes);
      if (!h)
        return err << "csef query: " << source << " line " << number << ": " << h.error() << "\n",
               kExitBadInput;
      if ((columns = *h)) continue;
    }
    Result<std::vector<double>> q =
        columns ? config::pick_columns(line, *columns) : parse_coordinate_list(line);
    if (!q)
      return err << "csef query: " << source << " line " << number << ": " << q.error() << "\n",
             kExitBadInput;
    if (static_cast<int>(q->size()) != d)
      return err << "csef query: " << source << " line " << number << ": " << q->size()
                 << " coordinates, the field has " << d << "\n",
             kExitBadInput;
    double value = 0.0;
    const runtime::Status s = grid->sample(q->data(), &value, g.data());
    std::snprintf(buf, sizeof buf, "%.9g", value);
    out << buf;
    for (double x : g) {
      std::snprintf(buf, sizeof buf, ",%.9g", x);
      out << buf;
    }
    out << "," << runtime::to_string(s) << "\n";
  }
  return kExitOk;
}

}  // namespace csef::cli
