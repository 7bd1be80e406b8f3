// The figures step of `csef simulate`, shared by every scenario: tools/plot_sim.py on the
// run's summary.csv and series.csv, then the names of the PNGs it drew.
#pragma once

#include <filesystem>
#include <ostream>

#include "csef/study/figure_script.hpp"
#include "csef/runtime/result.hpp"

namespace csef::study {

/// Draws sim_scores.png, sim_score_bands.png, sim_rmse.png, sim_hand_paths.png and
/// sim_activation.png into `dir`
/// and prints their names on `out`. The error is one line naming the figures and how to skip them.
inline Result<void> draw_sim_figures(const std::filesystem::path& dir, std::ostream& out) {
  Result<void> fig = run_figure_script(
      "plot_sim.py", {(dir / "summary.csv").string(), (dir / "series.csv").string(), dir.string()});
  if (!fig) return make_error("figures: " + fig.error() + " (use --no-figures to skip them)");
  out << "figures: " << (dir / "sim_scores.png").string() << ", "
      << (dir / "sim_score_bands.png").string() << ", "
      << (dir / "sim_rmse.png").string() << ", " << (dir / "sim_hand_paths.png").string() << ", "
      << (dir / "sim_activation.png").string() << "\n";
  return {};
}

}  // namespace csef::study
