// csef bake CONFIG.ini: config -> grid -> sampled field -> atomic HDF5 write
// (metadata::write_job), and the one line per file written.
#include <algorithm>
#include <iomanip>
#include <ostream>

#include "command_line.hpp"
#include "csef/baker/bake_csef.hpp"
#include "csef/formats/input_file.hpp"
#include "csef/metadata/write_job.hpp"

namespace csef::cli {
namespace po = boost::program_options;
namespace {

// " right" / " left" for a model with sides, "" otherwise.
std::string side_label(const BakeConfig& config, fields::Side side) {
  const fields::ModelEntry* m = fields::find_model(config.model);
  return m && m->has_sides ? " " + std::string(fields::to_string(side)) : "";
}

void print_tsef(const BakeConfig& config, const metadata::WrittenField& f, std::ostream& out) {
  std::string trees;
  for (const std::string& t : f.trees) trees += ", " + t;
  const baker::TsefBakeStats& s = *f.tsef;
  double h3 = 1.0;
  for (const auto& a : f.axes) h3 *= a.axis.spacing();
  out << "baked tsef " << config.model
      << side_label(config, f.side)
      << " (subject " << config.subject.name << ", task " << config.task << "): " << s.voxels
      << " voxels in " << std::fixed << std::setprecision(2) << s.seconds << " s on " << s.threads
      << " thread(s) (" << std::setprecision(0) << static_cast<double>(s.voxels) / std::max(s.seconds, 1e-9)
      << " voxels/s), " << s.reachable_voxels << " reachable (" << std::setprecision(4)
      << static_cast<double>(s.reachable_voxels) * h3 << (f.axes.size() == 3 ? " m^3" : " m^2")
      << "), max |FK(q*) - p| " << std::scientific << std::setprecision(1) << s.max_fk_error
      << " m -> " << f.path << trees << "\n" << std::defaultfloat;
}

void print_csef(const BakeConfig& config, const metadata::WrittenField& f, std::ostream& out) {
  const baker::BakeStats& stats = *f.csef;
  out << "baked " << f.kind << " " << config.model
      << side_label(config, f.side)
      << " (subject " << config.subject.name << ", task " << config.task << "): " << stats.nodes
      << " nodes in " << std::fixed << std::setprecision(3) << stats.seconds << " s on "
      << stats.threads << " thread(s), " << std::setprecision(1)
      << 100.0 * static_cast<double>(stats.inside_nodes) / static_cast<double>(stats.nodes)
      << "% inside Omega -> " << f.path << "\n" << std::defaultfloat;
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
       "refuse a bake whose planned peak memory (the whole process) is larger (bytes; K, M, G)");
  po::positional_options_description pos;
  pos.add("config", 1);
  ParsedCommand p = parse_command("bake", args, desc, pos, "CONFIG.ini [options]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;

  if (p.vm.count("out"))
    if (Result<void> name = formats::check_output_name("--out", p.vm["out"].as<std::string>(),
                                                       formats::OutputName::File);
        !name)
      return err << "csef bake: " << name.error() << "\n", kExitBadInput;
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
  const std::string path =
      p.vm.count("out") ? p.vm["out"].as<std::string>() : config->output;
  if (path.empty())
    return err << "csef bake: no output file: give --out or output.file in " << config->path
               << "\n",
           kExitBadInput;
  if (Result<void> name =
          formats::check_output_name("output.file", path, formats::OutputName::File);
      !name)
    return err << "csef bake: " << config->path << ": " << name.error() << "\n", kExitBadInput;

  Result<std::vector<metadata::WrittenField>> written =
      metadata::write_job(config.value(), path, options);
  if (!written) return err << "csef bake: " << written.error() << "\n", kExitBadInput;
  for (const metadata::WrittenField& f : written.value())
    f.tsef ? print_tsef(config.value(), f, out) : print_csef(config.value(), f, out);
  return kExitOk;
}

}  // namespace csef::cli
