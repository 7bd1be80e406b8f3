#include "csef/study/table1.hpp"

#include <chrono>
#include <map>
#include <random>
#include <sstream>
#include <utility>

#include "csef/metadata/attribute_names.hpp"
#include "csef/study/figure_script.hpp"
#include "csef/study/number_text.hpp"
#include "csef/study/path_output.hpp"
#include "csef/study/plan_session.hpp"
#include "csef/study/statistics.hpp"
#include "output_folder.hpp"

namespace csef::study {
// The file's own names, apart from the other studies' (a unity build compiles them as one).
namespace table1_detail {
namespace {

namespace fs = std::filesystem;

// One planner's random cases: counts, and sums over its successes.
struct Tally {
  int n = 0, success = 0;
  std::map<std::string, int> statuses;
  double avg_f_e = 0, max_f_e = 0, cart = 0, joint = 0;
  std::vector<double> times;
};

// The named cases: each planner's result per case, and the cases.csv and paths.csv texts.
struct NamedCases {
  std::vector<std::vector<PlannedCase>> results;  // [case][planner]
  std::string cases_csv, paths_csv;
};

struct RandomCases {
  std::map<planner::Method, Tally> tally;
  std::string csv;
  double seconds = 0.0;
};

// A 2-D field as CSV (axis 1, axis 2, value, reachable), for the Fig. 5 script.
std::string field_csv(const formats::FieldFile& f) {
  std::ostringstream o;
  o.precision(7);
  o << f.axes[0].name << "," << f.axes[1].name << ",value,reachable\n";
  const formats::Layer* reach = f.find_layer(metadata::kLayerReachable);
  const int nx = f.axes[0].axis.count, ny = f.axes[1].axis.count;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * ny + j;
      o << f.axes[0].axis.node(i) << "," << f.axes[1].axis.node(j) << "," << f.value.data[k] << ","
        << (reach ? static_cast<int>(reach->data[k]) : 1) << "\n";
    }
  return o.str();
}

NamedCases run_named_cases(PlanSession& s, const ExperimentConfig& c) {
  const int dof = s.dof(), task = s.task_dim();
  NamedCases named;
  std::ostringstream cases_csv, paths_csv;
  static const char* const kAxes[] = {"x", "y", "z"};
  cases_csv << "case,label,planner,status,branch_jumps,waypoints,avg_f_e,max_f_e,"
               "cartesian_length_m,joint_length_rad,final_error_m,time_s,success";
  for (int i = 0; i < task; ++i) cases_csv << ",target_" << kAxes[i];
  cases_csv << "\n";
  // f_e_csef: the analytic CSEF at each waypoint (the metrics' field), so that every planner's
  // profile is on one scale (f_e is the planner's own field: F_e of the voxels for TSEF A*).
  paths_csv.precision(10);
  paths_csv << "case,planner," << path_csv_header(dof, task) << ",f_e_csef\n";
  for (const PlanCase& pc : c.cases) {
    named.results.emplace_back();
    for (planner::Method k : kAllPlanners) {
      PlannedCase r = s.run(k, pc.start, pc.target, c.timing_repeats);
      const planner::PathMetrics& m = r.metrics;
      cases_csv << pc.name << ",\"" << pc.label << "\"," << to_string(k) << ","
                << planner::to_string(r.plan.status) << "," << r.plan.branch_jumps.size() << ","
                << r.plan.size() << "," << m.avg_f_e << "," << m.max_f_e << ","
                << m.cartesian_length << "," << m.joint_length << "," << m.final_error_m << ","
                << r.time_s << "," << (m.success ? 1 : 0);
      for (int i = 0; i < task; ++i) cases_csv << "," << pc.target[i];
      cases_csv << "\n";
      std::istringstream rows(path_csv_rows(r.plan, pc.name + "," + to_string(k) + ","));
      std::string row;
      for (std::size_t w = 0; std::getline(rows, row); ++w)
        paths_csv << row << "," << s.analytic_f_e(r.plan.q[w]) << "\n";
      named.results.back().push_back(std::move(r));
    }
  }
  named.cases_csv = cases_csv.str();
  named.paths_csv = paths_csv.str();
  return named;
}

RandomCases run_random_cases(PlanSession& s, const ExperimentConfig& c) {
  RandomCases out;
  std::mt19937_64 rng(c.seed);
  std::ostringstream csv;
  csv << "index,planner,status,success,avg_f_e,max_f_e,cartesian_length_m,"
         "joint_length_rad,final_error_m,time_s\n";
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < c.random_cases; ++i) {
    fields::JointVector start;
    fields::TaskVector target;
    s.random_case(rng, start, target);
    for (planner::Method k : kAllPlanners) {
      const PlannedCase r = s.run(k, start, target, 1);
      const planner::PathMetrics& m = r.metrics;
      Tally& t = out.tally[k];
      ++t.n;
      ++t.statuses[planner::to_string(r.plan.status)];
      t.times.push_back(r.time_s);
      if (m.success) {
        ++t.success;
        t.avg_f_e += m.avg_f_e, t.max_f_e += m.max_f_e, t.cart += m.cartesian_length,
            t.joint += m.joint_length;
      }
      csv << i << "," << to_string(k) << "," << planner::to_string(r.plan.status) << ","
          << (m.success ? 1 : 0) << "," << m.avg_f_e << "," << m.max_f_e << ","
          << m.cartesian_length << "," << m.joint_length << "," << m.final_error_m << ","
          << r.time_s << "\n";
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.csv = csv.str();
  return out;
}

// Table I proper: rows are metrics, columns case x planner (Markdown into md, CSV into csv).
void named_table(const ExperimentConfig& c, const NamedCases& named, std::ostream& md,
                 std::ostream& csv) {
  md << "# Table I: CSEF planner vs TSEF planner vs PTP\n\n"
     << "Config: `" << c.path << "`; model " << c.csef.model << "; metrics from the analytic "
     << "CSEF; computation time the median of " << c.timing_repeats << " runs.\n\n| Metric |";
  csv << "metric";
  for (const PlanCase& pc : c.cases)
    for (planner::Method k : kAllPlanners) {
      md << " " << pc.name << " " << to_string(k) << " |";
      csv << "," << pc.name << "_" << to_string(k);
    }
  md << "\n|---|";
  for (std::size_t i = 0; i < c.cases.size() * 3; ++i) md << "---:|";
  md << "\n";
  csv << "\n";
  struct Row {
    const char* name;
    double (*get)(const PlannedCase&);
    int precision;  // digits after the point; -1: 3 significant digits
  };
  const Row rows[] = {
      {"Average CSEF value", [](const PlannedCase& r) { return r.metrics.avg_f_e; }, 4},
      {"Maximum CSEF value", [](const PlannedCase& r) { return r.metrics.max_f_e; }, 4},
      {"Cartesian path length (m)", [](const PlannedCase& r) { return r.metrics.cartesian_length; },
       4},
      {"Joint space path length (rad)", [](const PlannedCase& r) { return r.metrics.joint_length; },
       4},
      {"Computation time (s)", [](const PlannedCase& r) { return r.time_s; }, -1},
  };
  for (const Row& row : rows) {
    md << "| " << row.name << " |";
    csv << "\"" << row.name << "\"";
    for (const auto& per_case : named.results)
      for (const PlannedCase& r : per_case) {
        const bool have = r.plan.size() > 0 && r.metrics.waypoints > 0;
        const double v = row.get(r);
        const std::string cell = row.precision < 0 ? sci(v) : num(v, row.precision);
        md << " " << (have || row.precision < 0 ? cell : "NA") << " |";
        csv << "," << (have || row.precision < 0 ? cell : "");
      }
    md << "\n";
    csv << "\n";
  }
  md << "| Status |";
  csv << "status";
  for (const auto& per_case : named.results)
    for (const PlannedCase& r : per_case) {
      md << " " << planner::to_string(r.plan.status) << (r.metrics.success ? "" : " (fail)")
         << " |";
      csv << "," << planner::to_string(r.plan.status);
    }
  md << "\n\n";
  csv << "\n";
}

// The random cases' success rates and means (Markdown into md, CSV into csv).
void random_table(const ExperimentConfig& c, const RandomCases& random, std::ostream& md,
                  std::ostream& csv) {
  md << "Success over " << c.random_cases << " random cases (seed " << c.seed
     << "; start uniform in Omega_0, target = FK of a uniform posture; success = reached within "
     << c.tolerances.target_m << " m, within the joint limits, no branch jump):\n\n"
     << "| Planner | Successes | Rate | 95 % interval (Wilson) | Median time (s) | "
        "Avg f_e | Max f_e | Cartesian length (m) | Joint length (rad) | Statuses |\n"
     << "|---|---:|---:|---|---:|---:|---:|---:|---:|---|\n";
  csv << "\nplanner,random_cases,successes,rate,wilson_low,wilson_high,median_time_s,"
         "mean_avg_f_e,mean_max_f_e,mean_cartesian_length_m,mean_joint_length_rad\n";
  for (planner::Method k : kAllPlanners) {
    const auto it = random.tally.find(k);
    const Tally t = it == random.tally.end() ? Tally{} : it->second;
    const auto [lo, hi] = wilson(t.success, t.n);
    const double rate = t.n ? static_cast<double>(t.success) / t.n : 0.0;
    const double d = t.success ? t.success : 1;
    std::string statuses;
    for (const auto& [name, count] : t.statuses)
      statuses += (statuses.empty() ? "" : ", ") + name + " " + std::to_string(count);
    md << "| " << to_string(k) << " | " << t.success << "/" << t.n << " | " << num(100 * rate, 1)
       << " % | [" << num(100 * lo, 1) << " %, " << num(100 * hi, 1) << " %] | "
       << sci(median(t.times)) << " | " << num(t.avg_f_e / d) << " | " << num(t.max_f_e / d)
       << " | " << num(t.cart / d) << " | " << num(t.joint / d) << " | " << statuses << " |\n";
    csv << to_string(k) << "," << t.n << "," << t.success << "," << rate << "," << lo << "," << hi
        << "," << median(t.times) << "," << t.avg_f_e / d << "," << t.max_f_e / d << ","
        << t.cart / d << "," << t.joint / d << "\n";
  }
  md << "\n(means over each planner's successful random cases)\n";
}

// The figures: the 2-DoF arm's over its fields' slices (Fig. 5), else 3-D hand paths and f_e
// profiles (the 4-DoF upper limb, whose fields have no 2-D picture). The scripts read the
// staged CSVs and write staged PNGs. Returns the figure files' names.
Result<std::vector<std::string>> draw_figures(OutputFolder& out, const PlanSession& s) {
  auto staged = [&](const char* name) { return out.files.staged_path(out.file(name)); };
  if (s.dof() == 2 && s.task_dim() == 2) {
    for (const auto& [name, field] :
         {std::pair{"tsef_field.csv", &s.tsef_file()}, std::pair{"csef_field.csv", &s.csef_file()}})
      if (Result<void> w = out.write(name, field_csv(*field)); !w) return make_error(w.error());
    if (Result<void> st = out.stage({"fig5_workspace.png", "fig5_joint_space.png"}); !st)
      return make_error(st.error());
    if (Result<void> f = run_figure_script(
            "plot_table1.py",
            {staged("tsef_field.csv"), staged("csef_field.csv"), staged("paths.csv"),
             staged("cases.csv"), staged("fig5_workspace.png"), staged("fig5_joint_space.png")});
        !f)
      return make_error(out.files.in_target_terms(f.error()));
    return std::vector<std::string>{"fig5_workspace.png", "fig5_joint_space.png"};
  }
  if (s.task_dim() != 3) return std::vector<std::string>{};
  if (Result<void> st = out.stage({"fig_4dof_hand_paths.png", "fig_4dof_f_e.png"}); !st)
    return make_error(st.error());
  if (Result<void> f = run_figure_script(
          "plot_table1_4dof.py", {staged("paths.csv"), staged("cases.csv"),
                                  staged("fig_4dof_hand_paths.png"), staged("fig_4dof_f_e.png")});
      !f)
    return make_error(out.files.in_target_terms(f.error()));
  return std::vector<std::string>{"fig_4dof_hand_paths.png", "fig_4dof_f_e.png"};
}

}  // namespace
}  // namespace table1_detail

Result<Table1Report> run_table1(const ExperimentConfig& c, const std::filesystem::path& dir,
                                const Table1Options& options) {
  using namespace table1_detail;
  // Refused before the run when it exists and is not a folder; created only when the outputs
  // are ready.
  if (Result<void> d = check_output_folder(dir); !d) return make_error(d.error());
  Result<std::unique_ptr<PlanSession>> session = PlanSession::create(c, true);
  if (!session) return make_error(session.error());
  PlanSession& s = *session.value();
  const NamedCases named = run_named_cases(s, c);
  const RandomCases random = run_random_cases(s, c);
  std::ostringstream md, csv;
  named_table(c, named, md, csv);
  random_table(c, random, md, csv);

  Result<std::unique_ptr<OutputFolder>> folder = OutputFolder::open(dir);
  if (!folder) return make_error(folder.error());
  OutputFolder& out = **folder;
  Table1Report report;
  report.files = {"table1.md", "table1.csv", "cases.csv", "paths.csv", "random.csv"};
  const std::string texts[] = {md.str(), csv.str(), named.cases_csv, named.paths_csv, random.csv};
  for (std::size_t i = 0; i < report.files.size(); ++i)
    if (Result<void> w = out.write(report.files[i], texts[i]); !w) return make_error(w.error());
  if (options.figures) {
    Result<std::vector<std::string>> figures = draw_figures(out, s);
    if (!figures) return make_error(figures.error());
    report.files.insert(report.files.end(), figures->begin(), figures->end());
  }
  if (Result<void> done = out.commit(); !done) return make_error(done.error());
  report.markdown = md.str();
  report.random_cases = c.random_cases;
  report.random_seconds = random.seconds;
  return report;
}

}  // namespace csef::study
