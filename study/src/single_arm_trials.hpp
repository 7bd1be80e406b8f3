// The guidance and drilling campaign in memory (no logs, no output), for studies built on
// it: the sensitivity sweep runs it once per point.
#pragma once

#include <string>
#include <vector>

#include "csef/runtime/result.hpp"
#include "csef/sim/trial.hpp"
#include "csef/study/paired_comparison.hpp"
#include "csef/study/sim_config.hpp"

namespace csef::study {

/// Every trial of `c` with each of its methods, as run_single_arm_study runs them; the
/// summaries' subjects are "S1 (right)". Errors as run_single_arm_study's (a subject whose
/// every start lies in Omega is refused).
Result<std::vector<sim::TrialSummary>> run_single_arm_trials(const SimConfig& c);

/// The paired comparison of the mean score, PTP - `m`, over one subject's trials (paired by
/// start and target), as the summary's reductions table computes it.
Result<PairedComparison> score_against_ptp(const std::vector<sim::TrialSummary>& summaries,
                                           const std::string& subject, sim::Method m);

}  // namespace csef::study
