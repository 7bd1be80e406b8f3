#include "score_course_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "csef/study/number_text.hpp"
#include "csef/study/statistics.hpp"

namespace csef::study {

std::string score_course_table(const std::string& columns, const std::vector<ActivationRow>& rows) {
  std::ostringstream md;
  md << "\nScore time course over the scored window (the onset, the motion and the hold): "
        "half time, s after the onset at which the surrogate first comes halfway from the "
        "start posture's score to the target posture's (mean +- sd over the trials that got "
        "there; reached: how many of them did); area, the surrogate's integral over the "
        "window (score x s).\n\n| "
     << columns << " | half time (s) | reached | area (score s) |\n|";
  for (std::size_t i = 0, n = std::count(columns.begin(), columns.end(), '|') + 1; i < n; ++i)
    md << " --- |";
  md << " --- | --- | --- |\n";
  for (const ActivationRow& r : rows) {
    SampleStat half, area;
    for (const sim::TrialSummary* s : r.trials) {
      if (std::isfinite(s->half_time)) half.v.push_back(s->half_time);
      area.v.push_back(s->score_area);
    }
    md << "| " << r.cells << " | " << (half.v.empty() ? std::string("-") : half.pm(3)) << " | "
       << half.v.size() << "/" << r.trials.size() << " | " << area.pm(3) << " |\n";
  }
  return md.str();
}

}  // namespace csef::study
