// Writing a planned path for people and programs: CSV (one row per waypoint: time, q, hand,
// f_e) and HDF5 (datasets time, q, hand, f_e, branch_jumps with units, and the planner and
// status as attributes), and text files. Every command's outputs go through one
// metadata::ProductFiles: each file is written under a hidden staging name beside its target
// and all are renamed into place together once all are written, so a reader never sees a
// half-written file or a mix of old and new outputs, and a target that is a directory,
// device, FIFO or socket is refused before anything is written (docs/hardening.md).
#pragma once

#include <string>
#include <vector>

#include "csef/metadata/product_files.hpp"
#include "csef/planner/plan.hpp"
#include "csef/runtime/result.hpp"

namespace csef::study {

/// Column names: t, q1..qn, x, y[, z], f_e (n = dof, the hand's task_dim coordinates).
std::string path_csv_header(int dof, int task_dim);
/// One CSV row per waypoint, with `prefix` (e.g. "a,csef,") before each row.
std::string path_csv_rows(const planner::Plan& plan, const std::string& prefix = "");

/// Stage `path` in `files` and write the path there (committed with the other files).
/// Errors name `path`.
Result<void> write_path_csv(metadata::ProductFiles& files, const std::string& path,
                            const planner::Plan& plan, int dof, int task_dim);
Result<void> write_path_hdf5(metadata::ProductFiles& files, const std::string& path,
                             const planner::Plan& plan, int dof, int task_dim);

/// The outputs of one planned path: PREFIX.csv, PREFIX.h5 and, when `figure`, PREFIX.png
/// (tools/plot_plan.py, titled `title`), staged and renamed into place together. Errors are
/// one line naming the file (or the figure script's failure).
Result<void> write_plan_files(const std::string& prefix, const planner::Plan& plan, int dof,
                              int task_dim, bool figure, const std::string& title);

/// Writes `text` to `path` exactly (no staging: `path` is a staged or scratch path).
/// Errors name `what` (the target the user asked for).
Result<void> write_text_to(const std::string& path, const std::string& text,
                           const std::string& what);
/// Stages `path` in `files` and writes `text` there (committed with the other files).
Result<void> write_text_file(metadata::ProductFiles& files, const std::string& path,
                             const std::string& text);
/// One file on its own: staged, written and renamed into place. Errors name the path.
Result<void> write_text_file(const std::string& path, const std::string& text);

}  // namespace csef::study
