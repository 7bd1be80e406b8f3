// csef bake CONFIG.ini: config -> grid -> sampled field -> atomic HDF5 write.
#include <algorithm>
#include <iomanip>
#include <ostream>

#include "command_line.hpp"
#include "product_files.hpp"
#include "csef/baker/bake_csef.hpp"
#include "csef/cli/bake_config.hpp"
#include "csef/cli/parse.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/formats/octomap_io.hpp"
#include "csef/metadata/job_files.hpp"

namespace csef::cli {
namespace po = boost::program_options;
namespace {

// "out/x.h5" -> "out/x" + suffix.
std::string with_suffix(const std::string& path, const std::string& suffix) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + suffix;
  return path.substr(0, dot) + suffix;
}

// " right" / " left" for a model with sides, "" otherwise.
std::string side_label(const BakeConfig& config, fields::Side side) {
  const fields::ModelEntry* m = fields::find_model(config.model);
  return m && m->has_sides ? " " + std::string(fields::to_string(side)) : "";
}

int bake_tsef_files(const BakeConfig& config, const std::string& path,
                    const baker::BakeOptions& options, std::ostream& out, std::ostream& err) {
  baker::TsefBakeOptions t;
  t.threads = options.threads;
  t.quiet = options.quiet;
  t.max_memory = options.max_memory;
  Result<std::vector<metadata::TsefProduct>> products = metadata::tsef_job_files(config, path, t);
  if (!products) return err << "csef bake: " << products.error() << "\n", kExitBadInput;
  // All files of all arms staged first, then renamed together (product_files.hpp).
  ProductFiles files;
  auto fail = [&](const std::string& e) {
    return err << "csef bake: " << files.in_target_terms(e) << "\n", kExitBadInput;
  };
  for (const metadata::TsefProduct& p : products.value()) {
    Result<std::string> h5 = files.stage(p.path);
    if (!h5) return fail(h5.error());
    if (Result<void> w = formats::write_field(h5.value(), p.file); !w) return fail(w.error());
    if (config.octomap) {
      const std::string ergo = with_suffix(p.path, ".ot"), color = with_suffix(p.path, ".color.ot");
      Result<std::string> e = files.stage(ergo);
      if (!e) return fail(e.error());
      if (Result<void> w = formats::write_ergo_octree(e.value(), p.file); !w) return fail(w.error());
      Result<std::string> c = files.stage(color);
      if (!c) return fail(c.error());
      if (Result<void> w = formats::write_color_octree(c.value(), p.file); !w) return fail(w.error());
    }
  }
  if (Result<void> w = files.commit(); !w) return fail(w.error());
  for (const metadata::TsefProduct& p : products.value()) {
    std::string trees;
    if (config.octomap)
      trees = ", " + with_suffix(p.path, ".ot") + ", " + with_suffix(p.path, ".color.ot");
    const baker::TsefBakeStats& s = p.stats;
    double h3 = 1.0;
    for (const auto& a : p.file.axes) h3 *= a.axis.spacing();
    out << "baked tsef " << config.model
        << side_label(config, p.side)
        << " (subject " << config.subject.name << ", task " << config.task << "): " << s.voxels
        << " voxels in " << std::fixed << std::setprecision(2) << s.seconds << " s on " << s.threads
        << " thread(s) (" << std::setprecision(0) << static_cast<double>(s.voxels) / std::max(s.seconds, 1e-9)
        << " voxels/s), " << s.reachable_voxels << " reachable (" << std::setprecision(4)
        << static_cast<double>(s.reachable_voxels) * h3 << (p.file.axes.size() == 3 ? " m^3" : " m^2")
        << "), max |FK(q*) - p| " << std::scientific << std::setprecision(1) << s.max_fk_error
        << " m -> " << p.path << trees << "\n" << std::defaultfloat;
  }
  return kExitOk;
}

}  // namespace

int run_bake(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()
      ("config", po::value<std::string>()->required(), "bake config (INI), see configs/")
      ("out,o", po::value<std::string>(), "output file (default: the config's output.file)")
      ("threads,j", po::value<std::string>(), "OpenMP threads (default: all cores)")
      ("quiet,q", "no progress bar")
      ("max-memory", po::value<std::string>()->default_value("4G"),
       "refuse grids whose outputs need more (bytes; K, M, G suffixes)");
  po::positional_options_description pos;
  pos.add("config", 1);
  ParsedCommand p = parse_command("bake", args, desc, pos, "CONFIG.ini [options]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;

  baker::BakeOptions options;
  options.quiet = p.vm.count("quiet") != 0;
  if (p.vm.count("threads")) {
    Result<long long> t = parse_integer(p.vm["threads"].as<std::string>(), 1, 1024);
    if (!t) return err << "csef bake: --threads: " << t.error() << "\n", kExitBadInput;
    options.threads = static_cast<int>(t.value());
  }
  Result<unsigned long long> mem = parse_bytes(p.vm["max-memory"].as<std::string>());
  if (!mem) return err << "csef bake: --max-memory: " << mem.error() << "\n", kExitBadInput;
  options.max_memory = mem.value();

  Result<BakeConfig> config = load_bake_config(p.vm["config"].as<std::string>());
  if (!config) return err << "csef bake: " << config.error() << "\n", kExitBadInput;
  options.store_gradient = config->store_gradient;
  const std::string path =
      p.vm.count("out") ? p.vm["out"].as<std::string>() : config->output;
  if (path.empty())
    return err << "csef bake: no output file: give --out or output.file in " << config->path
               << "\n",
           kExitBadInput;

  if (config->kind == "tsef") return bake_tsef_files(config.value(), path, options, out, err);
  Result<std::vector<metadata::BakeProduct>> products =
      metadata::csef_job_files(config.value(), path, options);
  if (!products) return err << "csef bake: " << products.error() << "\n", kExitBadInput;
  // Every product is baked before the first is written, and all are staged before any is
  // renamed into place, so a failed bake leaves the old product whole (product_files.hpp).
  ProductFiles files;
  for (metadata::BakeProduct& product : products.value()) {
    Result<std::string> staged = files.stage(product.path);
    if (!staged) return err << "csef bake: " << staged.error() << "\n", kExitBadInput;
    if (Result<void> w = formats::write_field(staged.value(), product.file); !w)
      return err << "csef bake: " << files.in_target_terms(w.error()) << "\n", kExitBadInput;
  }
  if (Result<void> w = files.commit(); !w)
    return err << "csef bake: " << w.error() << "\n", kExitBadInput;
  for (metadata::BakeProduct& product : products.value()) {
    const baker::BakeStats& stats = product.stats;
    out << "baked " << product.file.kind << " " << config->model
        << side_label(config.value(), product.side)
        << " (subject " << config->subject.name << ", task " << config->task << "): " << stats.nodes
        << " nodes in " << std::fixed << std::setprecision(3) << stats.seconds << " s on "
        << stats.threads << " thread(s), " << std::setprecision(1)
        << 100.0 * static_cast<double>(stats.inside_nodes) / static_cast<double>(stats.nodes)
        << "% inside Omega -> " << product.path << "\n" << std::defaultfloat;
  }
  return kExitOk;
}

}  // namespace csef::cli
