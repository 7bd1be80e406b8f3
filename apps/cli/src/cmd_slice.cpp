// csef slice FILE: a 2-D slice of a baked field through a point, as PNG and CSV, looked up
// with the runtime (what a planner sees, not the analytic field).
#include <cmath>
#include <fstream>
#include <ostream>

#include "command_line.hpp"
#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/attributes.hpp"
#include "csef/cli/parse.hpp"
#include "csef/cli/png_image.hpp"
#include "csef/formats/hdf5_io.hpp"

namespace csef::cli {
namespace po = boost::program_options;

int run_slice(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()
      ("file", po::value<std::string>()->required(), "baked field (.h5)")
      ("axes", po::value<std::string>()->default_value("1,2"), "the two axes of the slice (1-based)")
      ("at", po::value<std::string>(), "the point the slice passes through (default: q_opt, or the grid centre)")
      ("png", po::value<std::string>(), "write the slice as a PNG image")
      ("csv", po::value<std::string>(), "write the slice as CSV (x,y,value,gx,gy,status)")
      ("pixels", po::value<std::string>()->default_value("400"), "image width and height");
  po::positional_options_description pos;
  pos.add("file", 1);
  ParsedCommand p = parse_command("slice", args, desc, pos, "FILE.h5 --png OUT.png [--csv OUT.csv]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  if (!p.vm.count("png") && !p.vm.count("csv"))
    return err << "csef slice: give --png and/or --csv\n", kExitBadInput;
  Result<long long> pixels = parse_integer(p.vm["pixels"].as<std::string>(), 8, 4096);
  if (!pixels) return err << "csef slice: --pixels: " << pixels.error() << "\n", kExitBadInput;

  const std::string path = p.vm["file"].as<std::string>();
  Result<formats::FieldFile> file = formats::read_field(path);
  if (!file) return err << "csef slice: " << file.error() << "\n", kExitBadInput;
  Result<runtime::AnyGrid> grid = formats::to_runtime_grid(file.value());
  if (!grid) return err << "csef slice: " << path << ": " << grid.error() << "\n", kExitBadInput;
  const int d = grid->dim();

  Result<std::vector<int>> axes = parse_integer_list(p.vm["axes"].as<std::string>(), 1, d);
  if (!axes || axes->size() != 2 || (*axes)[0] == (*axes)[1])
    return err << "csef slice: --axes '" << p.vm["axes"].as<std::string>()
               << "': need two different axes in 1.." << d << "\n",
           kExitBadInput;
  if (d < 2) return err << "csef slice: " << path << ": a 1-D field has no 2-D slice\n", kExitBadInput;
  std::vector<double> at(static_cast<std::size_t>(d));
  for (int i = 0; i < d; ++i) at[i] = 0.5 * (grid->axes()[i].min + grid->axes()[i].max);
  if (Result<std::vector<double>> q = metadata::numbers_attribute(file.value(), metadata::kQOpt);
      q && static_cast<int>(q->size()) == d)
    at = *q;
  if (p.vm.count("at")) {
    Result<std::vector<double>> q = parse_real_list(p.vm["at"].as<std::string>());
    if (!q || static_cast<int>(q->size()) != d)
      return err << "csef slice: --at '" << p.vm["at"].as<std::string>() << "': need " << d
                 << " numbers\n",
             kExitBadInput;
    at = *q;
  }

  const int ax = (*axes)[0] - 1, ay = (*axes)[1] - 1;
  const int n = static_cast<int>(pixels.value());
  const runtime::Axis& X = grid->axes()[ax];
  const runtime::Axis& Y = grid->axes()[ay];
  std::vector<double> value(static_cast<std::size_t>(n) * n);
  std::vector<double> g(static_cast<std::size_t>(d));
  std::ofstream csv;
  if (p.vm.count("csv")) {
    csv.open(p.vm["csv"].as<std::string>());
    if (!csv) return err << "csef slice: " << p.vm["csv"].as<std::string>() << ": cannot write\n", kExitBadInput;
    csv << file->axes[ax].name << "," << file->axes[ay].name << ",value,g_" << file->axes[ax].name
        << ",g_" << file->axes[ay].name << ",status\n";
  }
  // Task-space fields hold a penalty where unreachable: drawn grey, kept out of the range.
  double cut = INFINITY;  // values above are drawn grey and kept out of the range
  // Anything above the largest reachable value is (interpolated with) the penalty.
  if (const formats::Layer* reach = file->find_layer("reachable")) {
    double top = 0.0;
    for (std::size_t i = 0; i < reach->data.size(); ++i)
      if (reach->data[i] != 0.0f) top = std::max(top, static_cast<double>(file->value.data[i]));
    cut = top * (1.0 + 1e-6);
  }
  double lo = INFINITY, hi = -INFINITY;
  std::vector<double> q = at;
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      q[ax] = X.min + (X.max - X.min) * (col + 0.5) / n;
      q[ay] = Y.max - (Y.max - Y.min) * (row + 0.5) / n;  // image rows run top-down
      double v = 0;
      const runtime::Status s = grid->sample(q.data(), &v, g.data());
      value[static_cast<std::size_t>(row) * n + col] = v;
      if (v <= cut) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      if (csv) csv << q[ax] << "," << q[ay] << "," << v << "," << g[ax] << "," << g[ay] << ","
                   << runtime::to_string(s) << "\n";
    }
  }
  if (p.vm.count("png")) {
    RgbImage img(n, n);
    const double span = hi > lo ? hi - lo : 1.0;
    const double step = 0.25;  // iso-lines every 0.25 rad of f_e
    for (int row = 0; row < n; ++row)
      for (int col = 0; col < n; ++col) {
        const double v = value[static_cast<std::size_t>(row) * n + col];
        auto c = viridis((v - lo) / span);
        if (v <= 0.0) c = {255, 255, 255};  // Omega
        if (v > cut) c = {160, 160, 160};  // unreachable (or blended with it)
        // Darken pixels where an iso-line crosses to the right or below neighbour.
        const double right = col + 1 < n ? value[static_cast<std::size_t>(row) * n + col + 1] : v;
        const double down = row + 1 < n ? value[static_cast<std::size_t>(row + 1) * n + col] : v;
        if (std::floor(v / step) != std::floor(right / step) ||
            std::floor(v / step) != std::floor(down / step))
          for (auto& ch : c) ch = static_cast<std::uint8_t>(ch * 0.55);
        img.set(col, row, c);
      }
    if (Result<void> w = write_png(p.vm["png"].as<std::string>(), img); !w)
      return err << "csef slice: " << w.error() << "\n", kExitBadInput;
  }
  out << "slice of " << path << " over " << file->axes[ax].name << " x " << file->axes[ay].name
      << ": value " << lo << " .. " << hi << " " << file->value.units
      << " (white: Omega, grey: unreachable, dark lines every 0.25)\n";
  return kExitOk;
}

}  // namespace csef::cli
