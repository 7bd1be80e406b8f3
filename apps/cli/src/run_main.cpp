#include <cstdio>
#include <iostream>
#include <string>

#include "csef/cli/commands.hpp"
#include "csef/formats/temporary_files.hpp"
#include "csef/runtime/version.hpp"

namespace csef::cli {

namespace {
constexpr const char* kUsage =
    "usage: csef <command> [options]\n"
    "\n"
    "commands:\n"
    "  bake CONFIG.ini    sample a field described by a config into an HDF5 file\n"
    "  inspect FILE       schema, axes, metadata, statistics and size of a baked file\n"
    "  query FILE         look up points (one per line, comma-separated) with gradients\n"
    "  verify FILE        compare a baked file with the analytic field it was made from\n"
    "  slice FILE         a 2-D slice of a baked field as PNG and CSV\n"
    "  score --q a,b,c,d  RULA score, its parts and the surrogate of one posture\n"
    "  assess RECORDING   grade recorded motion (BVH, OpenSim .mot/.sto) frame by frame\n"
    "  plan CONFIG.ini    plan one case (csef, tsef or ptp planner): path as CSV, HDF5, PNG\n"
    "  experiment table1  the paper's Table I and Fig. 5: three planners, named and random cases\n"
    "  simulate CONFIG    the HRC tasks in closed-loop simulation: Panda, controller, human\n"
    "\n"
    "'csef <command> --help' describes a command's options.\n";
// The one line for the temporaries of killed writers that this run removed (any command
// that writes removes those of its own targets: formats::remove_stale_temporaries).
void report_stale_temporaries(const std::string& command, std::ostream& err) {
  const formats::StaleTemporaries r = formats::take_stale_temporaries_report();
  if (r.files == 0) return;
  char size[32];
  std::snprintf(size, sizeof size, "%.1f MB", static_cast<double>(r.bytes) / 1e6);
  err << "csef " << command << ": removed " << r.files << " stale temporar"
      << (r.files == 1 ? "y" : "ies") << " (" << size << ") of writers that were killed, "
      << (r.files == 1 ? "" : "the first ") << r.first << "\n";
}

int run_command(const std::string& command, const Args& args, std::istream& in, std::ostream& out,
                std::ostream& err) {
  try {
    if (command == "bake") return run_bake(args, out, err);
    if (command == "inspect") return run_inspect(args, out, err);
    if (command == "query") return run_query(args, in, out, err);
    if (command == "verify") return run_verify(args, out, err);
    if (command == "slice") return run_slice(args, out, err);
    if (command == "score") return run_score(args, out, err);
    if (command == "assess") return run_assess(args, out, err);
    if (command == "plan") return run_plan(args, out, err);
    if (command == "experiment") return run_experiment(args, out, err);
#ifdef CSEF_HAVE_SIM
    if (command == "simulate") return run_simulate(args, out, err);
#endif
  } catch (const std::exception& e) {
    // Libraries return errors; this is the last line of defence, never the plan.
    err << "csef " << command << ": internal error: " << e.what() << "\n";
    return kExitBadInput;
  }
  err << "csef: unknown command '" << command << "' (see csef --help)\n";
  return kExitBadInput;
}

}  // namespace

int run_main(int argc, const char* const* argv, std::istream& in, std::ostream& out,
             std::ostream& err) {
  if (argc < 2) {
    err << kUsage;
    return kExitBadInput;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    out << kUsage;
    return kExitOk;
  }
  if (command == "--version") {
    out << "csef " << kVersion << "\n";
    return kExitOk;
  }
  const int code = run_command(command, Args(argv + 2, argv + argc), in, out, err);
  report_stale_temporaries(command, err);
  return code;
}

}  // namespace csef::cli
