// Writing a planned path for people and programs: CSV (one row per waypoint: time, q, hand,
// f_e) and HDF5 (datasets time, q, hand, f_e, branch_jumps with units, and the planner and
// status as attributes). Both are written to a temporary and renamed, so a reader never sees
// a half-written file.
#pragma once

#include <string>
#include <vector>

#include "csef/planner/plan.hpp"
#include "csef/runtime/result.hpp"

namespace csef::cli {

/// Column names: t, q1..qn, x, y[, z], f_e (n = dof, the hand's task_dim coordinates).
std::string path_csv_header(int dof, int task_dim);
/// One CSV row per waypoint, with `prefix` (e.g. "a,csef,") before each row.
std::string path_csv_rows(const planner::Plan& plan, const std::string& prefix = "");

Result<void> write_path_csv(const std::string& path, const planner::Plan& plan, int dof,
                            int task_dim);
Result<void> write_path_hdf5(const std::string& path, const planner::Plan& plan, int dof,
                             int task_dim);

/// Writes `text` to `path` through a temporary and a rename. Errors name the path.
Result<void> write_text_file(const std::string& path, const std::string& text);

}  // namespace csef::cli
