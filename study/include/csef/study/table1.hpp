// The paper's Table I and Fig. 5 (section V-A) as a study: the experiment config's named
// cases and N seeded random start/target pairs planned by the CSEF Case 2 planner, the TSEF
// A* baseline and the PTP baseline on fields baked in memory, each evaluated by the same
// metrics against the analytic CSEF (PlanSession). `csef experiment table1` and Python's
// `csef.study.table1` are two faces of run_table1.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "csef/runtime/result.hpp"
#include "csef/study/experiment_config.hpp"

namespace csef::study {

struct Table1Options {
  /// Draw the figures (tools/plot_table1.py for a planar arm, Fig. 5; plot_table1_4dof.py for
  /// a 3-D task space). They need python3 with matplotlib.
  bool figures = true;
};

struct Table1Report {
  std::string markdown;            ///< table1.md: the named cases and the random-case summary
  int random_cases = 0;            ///< how many random cases ran (x 3 planners)
  double random_seconds = 0.0;     ///< wall time of the random cases (s)
  std::vector<std::string> files;  ///< the file names written into the output folder, in order
};

/// Runs the experiment and writes table1.md, table1.csv, cases.csv, paths.csv, random.csv (and
/// the figures) into `dir`: created when missing; every file staged and renamed into place
/// together, so a run that fails leaves the folder as it was (and removes it again when it
/// was new). Errors are one line: the config's fields cannot be baked, `dir` exists and is
/// not a folder or cannot be written, a figure script failed.
Result<Table1Report> run_table1(const ExperimentConfig& config, const std::filesystem::path& dir,
                                const Table1Options& options = {});

}  // namespace csef::study
