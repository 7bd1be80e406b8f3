// csef simulate CONFIG --out DIR: the paper's HRC tasks (section V-B) in closed-loop
// simulation, the face of study::run_simulation (csef/study/simulation.hpp;
// docs/simulation.md): the options, and the study's lines printed as they come.
#include <ostream>

#include "command_line.hpp"
#include "csef/formats/input_file.hpp"
#include "csef/study/simulation.hpp"

namespace csef::cli {
namespace po = boost::program_options;

int run_simulate(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("config", po::value<std::string>()->required(),
                     "simulation config (configs/sim_*.ini)")(
      "out", po::value<std::string>()->required(), "output folder (created)")(
      "no-figures", "write no PNG (no python3 needed)")(
      "sensitivity", "run the sensitivity sweep instead (guidance, drilling; docs/simulation.md)")(
      "trials", po::value<std::string>(), "drilling: seeded workpieces per subject and start");
  po::positional_options_description pos;
  pos.add("config", 1);
  ParsedCommand p = parse_command("simulate", args, desc, pos, "CONFIG.ini --out DIR", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  if (Result<void> name = formats::check_output_name("--out", p.vm["out"].as<std::string>(),
                                                     formats::OutputName::Folder);
      !name)
    return err << "csef simulate: " << name.error() << "\n", kExitBadInput;
  study::SimulationOptions options;
  options.figures = !p.vm.count("no-figures");
  options.sensitivity = p.vm.count("sensitivity") != 0;
  if (p.vm.count("trials")) {
    Result<long long> n = parse_integer(p.vm["trials"].as<std::string>(), 1, 1000);
    if (!n) return err << "csef simulate: --trials: " << n.error() << "\n", kExitBadInput;
    options.trials = static_cast<int>(*n);
  }
  Result<void> run = study::run_simulation(p.vm["config"].as<std::string>(),
                                           p.vm["out"].as<std::string>(), options, out);
  if (!run) {
    err << "csef simulate: " << run.error() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace csef::cli
