// csef experiment table1: the paper's Table I and Fig. 5 (section V-A) regenerated -- the
// config's named cases and N seeded random start/target pairs planned by the CSEF Case 2
// planner, the TSEF A* baseline and the PTP baseline on fields baked in memory, evaluated
// by the same metrics; tables as Markdown and CSV, figures by tools/plot_table1.py.
#include <filesystem>
#include <ostream>

#include "command_line.hpp"
#include "csef/formats/input_file.hpp"
#include "csef/study/experiment_config.hpp"
#include "csef/study/figure_script.hpp"
#include "csef/study/number_text.hpp"
#include "csef/study/table1.hpp"

namespace csef::cli {
namespace po = boost::program_options;

int run_experiment(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("name", po::value<std::string>()->required(), "the experiment: table1")(
      "config", po::value<std::string>(),
      "experiment config (default: the shipped configs/table1_2dof.ini)")(
      "random", po::value<std::string>(),
      "number of seeded random start/target cases (default: the config's, 1000)")(
      "seed", po::value<std::string>(), "seed of the random cases (default: the config's)")(
      "out", po::value<std::string>()->required(), "output folder (created)")(
      "no-figures", "write no PNG (no python3 needed)");
  po::positional_options_description pos;
  pos.add("name", 1);
  ParsedCommand p =
      parse_command("experiment", args, desc, pos,
                    "table1 [--config CONFIG.ini] [--random N] [--seed S] --out DIR", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  auto fail = [&](const std::string& line) {
    err << "csef experiment: " << line << "\n";
    return kExitBadInput;
  };
  if (Result<void> name = formats::check_output_name("--out", p.vm["out"].as<std::string>(),
                                                     formats::OutputName::Folder);
      !name)
    return fail(name.error());
  if (p.vm["name"].as<std::string>() != "table1")
    return fail("unknown experiment '" + p.vm["name"].as<std::string>() + "' (expected table1)");
  std::string config_path;
  if (p.vm.count("config")) {
    config_path = p.vm["config"].as<std::string>();
  } else {
    Result<std::string> shipped = study::find_shipped("configs", "table1_2dof.ini");
    if (!shipped) return fail(shipped.error() + "; or give --config");
    config_path = shipped.value();
  }
  Result<study::ExperimentConfig> config = study::load_experiment_config(config_path);
  if (!config) return fail(config.error());
  if (p.vm.count("random")) {
    Result<long long> n = parse_integer(p.vm["random"].as<std::string>(), 0, 1000000);
    if (!n) return fail("--random: " + n.error());
    config->random_cases = static_cast<int>(n.value());
  }
  if (p.vm.count("seed")) {
    Result<long long> s = parse_integer(p.vm["seed"].as<std::string>(), 0, 1ll << 62);
    if (!s) return fail("--seed: " + s.error());
    config->seed = static_cast<std::uint64_t>(s.value());
  }
  const std::filesystem::path dir = p.vm["out"].as<std::string>();
  study::Table1Options options;
  options.figures = !p.vm.count("no-figures");
  Result<study::Table1Report> report = study::run_table1(config.value(), dir, options);
  if (!report) return fail(report.error());
  out << report->markdown << "\n"
      << report->random_cases << " random cases x 3 planners in "
      << study::num(report->random_seconds, 2) << " s\n"
      << "wrote " << (dir / report->files.front()).string();
  for (std::size_t i = 1; i < report->files.size(); ++i) out << ", " << report->files[i];
  out << " in " << dir.string() << "\n";
  return kExitOk;
}

}  // namespace csef::cli
