#include "activation_table.hpp"

#include <algorithm>
#include <sstream>

#include "csef/sim/arm26_muscles.hpp"
#include "csef/study/number_text.hpp"
#include "csef/study/statistics.hpp"

namespace csef::study {

const std::vector<MuscleGroup>& paper_muscles() {
  static const std::vector<MuscleGroup> groups = {{"anterior deltoid", {"DELT1"}},
                                                  {"posterior deltoid", {"DELT3"}},
                                                  {"biceps", {"BIClong", "BICshort"}},
                                                  {"triceps", {"TRIlong", "TRIlat", "TRImed"}},
                                                  {"brachialis", {"BRA"}}};
  return groups;
}

double group_activation(const sim::TrialSummary& s, const MuscleGroup& g) {
  const auto& names = sim::kArm26MuscleNames;
  double sum = 0.0;
  for (std::string_view head : g.heads) {
    const auto i = std::find(names.begin(), names.end(), head) - names.begin();
    if (i < s.activation.mean_activation.size()) sum += s.activation.mean_activation[i];
  }
  return sum / static_cast<double>(g.heads.size());
}

std::string activation_table(const std::string& columns, const std::vector<ActivationRow>& rows) {
  std::ostringstream md;
  md << "\nMuscle activation (static optimisation of the human's joint torques, "
        "docs/muscles.md): mean +- sd over the trials of each muscle's time-mean activation "
        "over the scored window (the onset, the motion and the hold; 0..1; biceps and triceps: "
        "the mean of their heads); reserve: % of "
        "that time a joint needed more torque than the muscles give.\n\n| "
     << columns << " |";
  std::string rule = "|";
  for (std::size_t i = 0, n = std::count(columns.begin(), columns.end(), '|') + 1; i < n; ++i)
    rule += " --- |";
  for (const MuscleGroup& g : paper_muscles()) {
    md << " " << g.label << " |";
    rule += " --- |";
  }
  md << " reserve (%) |\n" << rule << " --- |\n";
  for (const ActivationRow& r : rows) {
    md << "| " << r.cells << " |";
    for (const MuscleGroup& g : paper_muscles()) {
      SampleStat a;
      for (const sim::TrialSummary* s : r.trials) a.v.push_back(group_activation(*s, g));
      md << " " << a.pm(3) << " |";
    }
    SampleStat reserve;
    for (const sim::TrialSummary* s : r.trials)
      reserve.v.push_back(100.0 * s->activation.reserve_fraction);
    md << " " << reserve.pm(1) << " |\n";
  }
  return md.str();
}

}  // namespace csef::study
