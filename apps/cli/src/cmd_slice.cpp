// csef slice FILE: a 2-D slice of a baked field through a point, as CSV and a PNG drawn from
// it by tools/plot_slice.py (matplotlib), looked up with the runtime (what a planner sees,
// not the analytic field).
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "command_line.hpp"
#include "csef/study/figure_script.hpp"
#include "csef/study/path_output.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/formats/input_file.hpp"
#include "csef/metadata/field_slice.hpp"

namespace csef::cli {
namespace po = boost::program_options;
using study::run_figure_script;

namespace {

// The point the slice passes through: --at, else the file's q_opt, else the grid's centre.
Result<std::vector<double>> slice_point(const formats::FieldFile& file,
                                        const po::variables_map& vm) {
  if (!vm.count("at")) return metadata::default_slice_point(file);
  const std::string text = vm["at"].as<std::string>();
  Result<std::vector<double>> q = parse_real_list(text);
  if (!q || q->size() != file.axes.size())
    return make_error("--at '" + text + "': need " + std::to_string(file.axes.size()) +
                      " numbers");
  return q;
}

// tools/plot_slice.py on the slice's CSV into the (staged) PNG.
Result<void> draw_slice(const std::string& path, const formats::FieldFile& file,
                        const metadata::SliceRequest& r, double cut, const std::string& csv_path,
                        const std::string& png_path) {
  std::ostringstream range;
  range.precision(17);
  range << (std::isfinite(cut) ? cut : -1.0);
  const std::string fixed = metadata::fixed_coordinates(file, r);
  const std::string title =
      path + ": " + file.value.long_name + (fixed.empty() ? "" : " at " + fixed);
  const formats::AxisInfo& X = file.axes[r.ax];
  const formats::AxisInfo& Y = file.axes[r.ay];
  return run_figure_script(
      "plot_slice.py", {csv_path, png_path, X.name + " (" + X.units + ")",
                        Y.name + " (" + Y.units + ")",
                        "value (" + file.value.units + ")", range.str(), title});
}

// At least one of --png and --csv, each naming a file: not empty, no trailing '/', no directory.
Result<void> check_slice_outputs(const po::variables_map& vm) {
  if (!vm.count("png") && !vm.count("csv")) return make_error("give --png and/or --csv");
  for (const char* option : {"png", "csv"})
    if (vm.count(option))
      if (Result<void> name = formats::check_output_name(
              std::string("--") + option, vm[option].as<std::string>(), formats::OutputName::File);
          !name)
        return name;
  return {};
}

}  // namespace

int run_slice(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("file", po::value<std::string>()->required(), "baked field (.h5)")(
      "axes", po::value<std::string>()->default_value("1,2"),
      "the two axes of the slice (1-based)")(
      "at", po::value<std::string>(),
      "the point the slice passes through (default: q_opt, or the grid centre)")(
      "png", po::value<std::string>(),
      "write the slice as a PNG image (tools/plot_slice.py: python3, matplotlib)")(
      "csv", po::value<std::string>(), "write the slice as CSV (x,y,value,gx,gy,status, then the fixed coordinates)")(
      "pixels", po::value<std::string>()->default_value("400"), "image width and height");
  po::positional_options_description pos;
  pos.add("file", 1);
  ParsedCommand p =
      parse_command("slice", args, desc, pos, "FILE.h5 --png OUT.png [--csv OUT.csv]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  if (Result<void> names = check_slice_outputs(p.vm); !names)
    return err << "csef slice: " << names.error() << "\n", kExitBadInput;
  Result<long long> pixels = parse_integer(p.vm["pixels"].as<std::string>(), 8, 4096);
  if (!pixels) return err << "csef slice: --pixels: " << pixels.error() << "\n", kExitBadInput;

  const std::string path = p.vm["file"].as<std::string>();
  Result<formats::FieldFile> file = load_field(path);
  if (!file) return err << "csef slice: " << file.error() << "\n", kExitBadInput;
  Result<runtime::AnyGrid> grid = formats::to_runtime_grid(file.value());
  if (!grid) return err << "csef slice: " << path << ": " << grid.error() << "\n", kExitBadInput;
  const int d = static_cast<int>(file->axes.size());
  if (d < 2)
    return err << "csef slice: " << path << ": a 1-D field has no 2-D slice\n", kExitBadInput;
  Result<std::vector<int>> axes = parse_integer_list(p.vm["axes"].as<std::string>(), 1, d);
  if (!axes || axes->size() != 2 || (*axes)[0] == (*axes)[1])
    return err << "csef slice: --axes '" << p.vm["axes"].as<std::string>()
               << "': need two different axes in 1.." << d << "\n",
           kExitBadInput;
  Result<std::vector<double>> at = slice_point(*file, p.vm);
  if (!at) return err << "csef slice: " << at.error() << "\n", kExitBadInput;
  const metadata::SliceRequest request{(*axes)[0] - 1, (*axes)[1] - 1,
                                       static_cast<int>(pixels.value()), *at};
  if (Result<void> ok = metadata::check_slice(*file, request); !ok)
    return err << "csef slice: " << path << ": " << ok.error() << "\n", kExitBadInput;
  // Every output staged and renamed into place together (path_output.hpp). The PNG is drawn
  // from the CSV: without --csv that is a scratch file beside the PNG, removed at the end.
  metadata::ProductFiles files;
  const bool keep_csv = p.vm.count("csv") != 0;
  const std::string csv_target = keep_csv ? p.vm["csv"].as<std::string>() : std::string();
  std::string csv_path;
  if (keep_csv) {
    Result<std::string> staged = files.stage(csv_target);
    if (!staged) return err << "csef slice: " << staged.error() << "\n", kExitBadInput;
    csv_path = staged.value();
  }
  std::string png_path;
  if (p.vm.count("png")) {
    Result<std::string> staged = files.stage(p.vm["png"].as<std::string>());
    if (!staged) return err << "csef slice: " << staged.error() << "\n", kExitBadInput;
    png_path = staged.value();
    if (!keep_csv) csv_path = files.scratch(p.vm["png"].as<std::string>());
  }
  const std::string csv_name =
      keep_csv ? csv_target : p.vm["png"].as<std::string>() + " (the CSV it is drawn from)";
  std::ofstream csv(csv_path, std::ios::binary);  // staged or scratch: never the target itself
  if (!csv) return err << "csef slice: " << csv_name << ": cannot write\n", kExitBadInput;
  const metadata::SliceRange range = metadata::write_slice_csv(*file, *grid, request, csv);
  csv.close();
  if (!csv) return err << "csef slice: " << csv_name << ": write failed\n", kExitBadInput;
  if (p.vm.count("png")) {
    if (Result<void> fig = draw_slice(path, *file, request, range.cut, csv_path, png_path); !fig)
      return err << "csef slice: " << files.in_target_terms(fig.error()) << "\n", kExitBadInput;
  }
  if (Result<void> c = files.commit(); !c)
    return err << "csef slice: " << c.error() << "\n", kExitBadInput;
  const std::string fixed = metadata::fixed_coordinates(*file, request);
  out << "slice of " << path << " over " << file->axes[request.ax].name << " x "
      << file->axes[request.ay].name << (fixed.empty() ? "" : " at " + fixed) << ": value "
      << range.lo << " .. " << range.hi << " " << file->value.units
      << " (white: Omega, grey: unreachable, dark lines every 0.25)\n";
  return kExitOk;
}

}  // namespace csef::cli
