// PlanSession: the fields of an experiment config baked in memory (the CSEF on its joint
// grid, the TSEF on its voxels), and the three planners run on them for one start/target
// pair -- the CSEF Case 2 planner, the TSEF A* baseline and the PTP baseline -- each
// evaluated by the same metrics against the analytic CSEF. The model is chosen by the C++
// type held in the TSEF definition, never by its name.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <string_view>

#include "csef/study/experiment_config.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/planner/method.hpp"
#include "csef/planner/metrics.hpp"
#include "csef/planner/plan.hpp"
#include "csef/planner/tsef_graph.hpp"

namespace csef::study {

/// The planners Table I compares, in its column order.
inline constexpr planner::Method kAllPlanners[] = {planner::Method::Csef, planner::Method::Tsef,
                                                   planner::Method::Ptp};

/// The Table I planner named "csef", "tsef" or "ptp" (planner::to_string); the error lists
/// the choices.
Result<planner::Method> parse_planner(std::string_view text);

struct PlannedCase {
  planner::Plan plan;
  planner::PathMetrics metrics;
  double time_s = 0.0;  ///< median wall time of the repeats (s)
};

/// A TsefGraph from a kind-tsef field file's layers (value, reachable, q_star). Errors name
/// the missing or mis-sized layer.
Result<planner::TsefGraph> tsef_graph(const formats::FieldFile& tsef);

class PlanSession {
 public:
  /// Bakes both fields of `config` in memory (quiet: no progress bars). Errors are one line.
  static Result<std::unique_ptr<PlanSession>> create(const ExperimentConfig& config, bool quiet);
  ~PlanSession();

  int dof() const noexcept;
  int task_dim() const noexcept;
  /// p0 + FK(q) (m, task frame).
  fields::TaskVector hand(const fields::JointVector& q) const noexcept;
  /// The analytic CSEF f_e(q) (weighted rad), the metrics' reference field.
  double analytic_f_e(const fields::JointVector& q) const;
  /// A start posture uniform in Omega_0 and a target p0 + FK(q') with q' uniform in Omega_0
  /// (so reachable), from `rng`.
  void random_case(std::mt19937_64& rng, fields::JointVector& start,
                   fields::TaskVector& target) const;

  /// Plans with `kind` from `start` (rad) to `target` (m), timing the median of `repeats`
  /// runs, and evaluates the last plan. Never throws for bad numbers: they become statuses.
  PlannedCase run(planner::Method kind, const fields::JointVector& start,
                  const fields::TaskVector& target, int repeats);

  const formats::FieldFile& csef_file() const noexcept;
  const formats::FieldFile& tsef_file() const noexcept;

 private:
  struct State;
  explicit PlanSession(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

}  // namespace csef::study
