// The score's time course in the simulation summaries (single-arm and co-carrying): per row
// of trials, how soon the score comes halfway from the start posture's to the target
// posture's, and its area over the scored window (sim::ScoreCourse).
#pragma once

#include <string>
#include <vector>

#include "activation_table.hpp"

namespace csef::study {

/// The table, after a paragraph saying what it holds; `columns` names the leading cells.
std::string score_course_table(const std::string& columns, const std::vector<ActivationRow>& rows);

}  // namespace csef::study
