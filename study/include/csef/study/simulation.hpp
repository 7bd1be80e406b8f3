// The paper's HRC tasks (section V-B) replayed in closed-loop simulation as a study
// (docs/simulation.md): every trial of a scenario config planned by each method with the
// same start and target, executed by the Panda impedance controller(s) with the simulated
// human holding the handle or the object. `csef simulate` and Python's `csef.study.simulate`
// are two faces of run_simulation.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "csef/runtime/result.hpp"
#include "csef/study/cocarrying_config.hpp"
#include "csef/study/sim_config.hpp"

namespace csef::study {

/// The refusal of a subject whose every start posture lies inside Omega (after the subject's
/// name): a trial there has f_e = 0 and no gradient to follow, so it cannot test the field.
inline constexpr const char* kEveryStartInOmega =
    "every start is in Omega: f_e is zero and the trial cannot test the field";

struct SimulationOptions {
  bool figures = true;  ///< draw sim_*.png (tools/plot_sim.py; python3 with matplotlib)
  /// Run the sensitivity sweep (run_sensitivity_study) instead of the campaign.
  bool sensitivity = false;
  /// Trials per subject and start (0: the config's). Drilling only: its seeded workpiece
  /// positions (drilling.workpieces, the paper's 3 by default) are the trials' variation;
  /// guidance and co-carrying trials are deterministic, so more of them would repeat.
  int trials = 0;
};

/// Reads the scenario config at `config_path` (guidance or drilling: SimConfig; cocarrying:
/// CocarryingConfig) and runs it into `dir` (below). Errors as the runs below, and the
/// config's own (one line naming file, key and value).
Result<void> run_simulation(const std::string& config_path, const std::filesystem::path& dir,
                            const SimulationOptions& options, std::ostream& out);

/// Guidance or drilling: bakes each subject's CSEF in memory, runs every subject x start (x
/// workpiece) trial with each of the config's methods and writes one HDF5 log per trial and
/// method into dir/trials/, summary.csv (a row per trial and method), series.csv (the
/// curves, every 20th tick), summary.md (Table II-like mean +- sd per subject and arm, and
/// each method's reduction against PTP) and the figures. A line per trial and the
/// reductions table are printed on `out`. Errors are one line naming the subject or trial.
Result<void> run_single_arm_study(const SimConfig& config, const std::filesystem::path& dir,
                                  const SimulationOptions& options, std::ostream& out);

/// Guidance or drilling: the sensitivity sweep (docs/simulation.md, "Sensitivity"). The
/// whole campaign (CSEF and PTP, in memory: no logs) is rerun with one modelling choice
/// changed at a time around the config's own: the follower's joint stiffness and intent time
/// constant at half and twice the config's, what its intent follows (the swivel), tau 0.5
/// below and above each subject's, and the other timing rule. Writes sensitivity.csv and
/// sensitivity.md (per point and subject the mean scores, the reduction with its 95 %
/// interval and Wilcoxon p, the share with f_e > 0; a refused point says why) and
/// sensitivity.png (tools/plot_sensitivity.py). Errors: the config's own.
Result<void> run_sensitivity_study(const SimConfig& config, const std::filesystem::path& dir,
                                   const SimulationOptions& options, std::ostream& out);

/// Co-carrying: every subject x object x start trial on two Pandas, CSEF (the bimanual
/// planner) against PTP; as above, with one log per trial and method (groups left/ and
/// right/, each with its robot's base pose), summary.csv (a row per trial, method and arm)
/// and the paper's Table II side by side with ours (table2.md, table2.csv).
Result<void> run_cocarrying_study(const CocarryingConfig& config, const std::filesystem::path& dir,
                                  const SimulationOptions& options, std::ostream& out);

}  // namespace csef::study
