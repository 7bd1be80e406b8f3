// csef slice FILE: a 2-D slice of a baked field through a point, as CSV and a PNG drawn from
// it by tools/plot_slice.py (matplotlib), looked up with the runtime (what a planner sees,
// not the analytic field).
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "command_line.hpp"
#include "csef/study/figure_script.hpp"
#include "csef/cli/parse.hpp"
#include "csef/study/path_output.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/attributes.hpp"

namespace csef::cli {
namespace po = boost::program_options;
using study::run_figure_script;

namespace {

// Task-space fields hold a penalty where unreachable: anything above the largest reachable
// value is (interpolated with) the penalty, drawn grey and kept out of the range. Infinity
// for a field without a reachable layer.
double unreachable_cut(const formats::FieldFile& file) {
  const formats::Layer* reach = file.find_layer(metadata::kLayerReachable);
  if (!reach) return INFINITY;
  double top = 0.0;
  for (std::size_t i = 0; i < reach->data.size(); ++i)
    if (reach->data[i] != 0.0f) top = std::max(top, static_cast<double>(file.value.data[i]));
  return top * (1.0 + 1e-6);
}

// The n x n slice over axes ax, ay through `at`, looked up with the runtime and streamed as
// CSV rows (4096^2 pixels are a GB of text); the range of the values at or below `cut`.
std::pair<double, double> sample_slice(const runtime::AnyGrid& grid, int ax, int ay, int n,
                                       std::vector<double> q, double cut, std::ostream& csv) {
  const runtime::Axis& X = grid.axes()[ax];
  const runtime::Axis& Y = grid.axes()[ay];
  std::vector<double> g(q.size());
  double lo = INFINITY, hi = -INFINITY;
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      q[ax] = X.min + (X.max - X.min) * (col + 0.5) / n;
      q[ay] = Y.max - (Y.max - Y.min) * (row + 0.5) / n;  // image rows run top-down
      double v = 0;
      const runtime::Status s = grid.sample(q.data(), &v, g.data());
      if (v <= cut) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      csv << q[ax] << "," << q[ay] << "," << v << "," << g[ax] << "," << g[ay] << ","
          << runtime::to_string(s) << "\n";
    }
  }
  return {lo, hi};
}

// The point the slice passes through: --at, else the file's q_opt, else the grid's centre.
Result<std::vector<double>> slice_point(const formats::FieldFile& file,
                                        const runtime::AnyGrid& grid, const po::variables_map& vm) {
  const int d = grid.dim();
  Result<std::vector<double>> at = slice_point(*file, *grid, p.vm);
  if (!at) return err << "csef slice: " << at.error() << "\n", kExitBadInput;

  const int ax = (*axes)[0] - 1, ay = (*axes)[1] - 1;
  const int n = static_cast<int>(pixels.value());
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
  // Streamed (4096^2 pixels are a GB of text), to the staged or scratch path only.
  std::ofstream csv(csv_path, std::ios::binary);
  if (!csv) return err << "csef slice: " << csv_name << ": cannot write\n", kExitBadInput;
  csv << file->axes[ax].name << "," << file->axes[ay].name << ",value,g_" << file->axes[ax].name
      << ",g_" << file->axes[ay].name << ",status\n";
  const double cut = unreachable_cut(*file);
  const auto [lo, hi] = sample_slice(*grid, ax, ay, n, *at, cut, csv);
  csv.close();
  if (!csv) return err << "csef slice: " << csv_name << ": write failed\n", kExitBadInput;
  if (p.vm.count("png")) {
    if (Result<void> fig = draw_slice(path, *file, ax, ay, cut, csv_path, png_path); !fig)
      return err << "csef slice: " << files.in_target_terms(fig.error()) << "\n", kExitBadInput;
  }
  if (Result<void> c = files.commit(); !c)
    return err << "csef slice: " << c.error() << "\n", kExitBadInput;
  out << "slice of " << path << " over " << file->axes[ax].name << " x " << file->axes[ay].name
      << ": value " << lo << " .. " << hi << " " << file->value.units
      << " (white: Omega, grey: unreachable, dark lines every 0.25)\n";
  return kExitOk;
}

}  // namespace csef::cli
