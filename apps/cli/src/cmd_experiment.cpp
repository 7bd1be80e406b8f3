// csef experiment table1: the paper's Table I and Fig. 5 (section V-A) regenerated -- the
// config's named cases and N seeded random start/target pairs planned by the CSEF Case 2
// planner, the TSEF A* baseline and the PTP baseline on fields baked in memory, evaluated
// by the same metrics; tables as Markdown and CSV, figures by tools/plot_table1.py.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <random>
#include <sstream>

#include "command_line.hpp"
#include "csef/cli/experiment_config.hpp"
#include "csef/cli/figure_script.hpp"
#include "csef/cli/parse.hpp"
#include "csef/cli/path_output.hpp"
#include "csef/cli/plan_session.hpp"
#include "number_text.hpp"

namespace csef::cli {
namespace po = boost::program_options;

namespace {

// 95 % Wilson score interval of k successes in n trials.
std::pair<double, double> wilson(int k, int n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4.0 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string sci(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

struct Tally {
  int n = 0, success = 0;
  std::map<std::string, int> statuses;
  double avg_f_e = 0, max_f_e = 0, cart = 0, joint = 0;  // sums over successes
  std::vector<double> times;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::string field_csv(const formats::FieldFile& f) {
  std::ostringstream o;
  o.precision(7);
  o << f.axes[0].name << "," << f.axes[1].name << ",value,reachable\n";
  const formats::Layer* reach = f.find_layer("reachable");
  const int nx = f.axes[0].axis.count, ny = f.axes[1].axis.count;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * ny + j;
      o << f.axes[0].axis.node(i) << "," << f.axes[1].axis.node(j) << "," << f.value.data[k] << ","
        << (reach ? static_cast<int>(reach->data[k]) : 1) << "\n";
    }
  return o.str();
}

}  // namespace

int run_experiment(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("name", po::value<std::string>()->required(), "the experiment: table1")(
      "config", po::value<std::string>(),
      "experiment config (default: the shipped configs/table1_2dof.ini)")(
      "random", po::value<std::string>(),
      "number of seeded random start/target cases (default: the config's, 1000)")(
      "seed", po::value<std::string>(), "seed of the random cases (default: the config's)")(
      "out", po::value<std::string>()->required(), "output folder (created)")(
      "no-figures", "write no PNG (no python3 needed)");
  po::positional_options_description pos;
  pos.add("name", 1);
  ParsedCommand p =
      parse_command("experiment", args, desc, pos,
                    "table1 [--config CONFIG.ini] [--random N] [--seed S] --out DIR", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  auto fail = [&](const std::string& line) {
    err << "csef experiment: " << line << "\n";
    return kExitBadInput;
  };
  if (p.vm["name"].as<std::string>() != "table1")
    return fail("unknown experiment '" + p.vm["name"].as<std::string>() + "' (expected table1)");
  std::string config_path;
  if (p.vm.count("config")) {
    config_path = p.vm["config"].as<std::string>();
  } else {
    Result<std::string> shipped = find_shipped("configs", "table1_2dof.ini");
    if (!shipped) return fail(shipped.error() + "; or give --config");
    config_path = shipped.value();
  }
  Result<ExperimentConfig> config = load_experiment_config(config_path);
  if (!config) return fail(config.error());
  if (p.vm.count("random")) {
    Result<long long> n = parse_integer(p.vm["random"].as<std::string>(), 0, 1000000);
    if (!n) return fail("--random: " + n.error());
    config->random_cases = static_cast<int>(n.value());
  }
  if (p.vm.count("seed")) {
    Result<long long> s = parse_integer(p.vm["seed"].as<std::string>(), 0, 1ll << 62);
    if (!s) return fail("--seed: " + s.error());
    config->seed = static_cast<std::uint64_t>(s.value());
  }
  const std::filesystem::path dir = p.vm["out"].as<std::string>();
  // Refused before the run when it exists and is not a folder; created only when the outputs
  // are ready, and removed again (when it was new and stays empty) if writing them fails.
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    return fail(dir.string() + ": exists and is not a folder");

  Result<std::unique_ptr<PlanSession>> session = PlanSession::create(config.value(), true);
  if (!session) return fail(session.error());
  PlanSession& s = *session.value();
  const int dof = s.dof(), task = s.task_dim();
  const ExperimentConfig& c = config.value();

  // The named cases.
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
  std::vector<std::vector<PlannedCase>> named;
  for (const PlanCase& pc : c.cases) {
    named.emplace_back();
    for (PlannerKind k : kAllPlanners) {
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
      named.back().push_back(std::move(r));
    }
  }

  // The random cases.
  std::mt19937_64 rng(c.seed);
  std::ostringstream random_csv;
  random_csv << "index,planner,status,success,avg_f_e,max_f_e,cartesian_length_m,"
                "joint_length_rad,final_error_m,time_s\n";
  std::map<PlannerKind, Tally> tally;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < c.random_cases; ++i) {
    fields::JointVector start;
    fields::TaskVector target;
    s.random_case(rng, start, target);
    for (PlannerKind k : kAllPlanners) {
      const PlannedCase r = s.run(k, start, target, 1);
      const planner::PathMetrics& m = r.metrics;
      Tally& t = tally[k];
      ++t.n;
      ++t.statuses[planner::to_string(r.plan.status)];
      t.times.push_back(r.time_s);
      if (m.success) {
        ++t.success;
        t.avg_f_e += m.avg_f_e, t.max_f_e += m.max_f_e, t.cart += m.cartesian_length,
            t.joint += m.joint_length;
      }
      random_csv << i << "," << to_string(k) << "," << planner::to_string(r.plan.status) << ","
                 << (m.success ? 1 : 0) << "," << m.avg_f_e << "," << m.max_f_e << ","
                 << m.cartesian_length << "," << m.joint_length << "," << m.final_error_m << ","
                 << r.time_s << "\n";
    }
  }
  const double random_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Table I: rows are metrics, columns case x planner.
  std::ostringstream md, csv;
  md << "# Table I: CSEF planner vs TSEF planner vs PTP\n\n"
     << "Config: `" << c.path << "`; model " << c.csef.model << "; metrics from the analytic "
     << "CSEF; computation time the median of " << c.timing_repeats << " runs.\n\n| Metric |";
  csv << "metric";
  for (const PlanCase& pc : c.cases)
    for (PlannerKind k : kAllPlanners) {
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
    int precision;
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
    for (const auto& per_case : named)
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
  for (const auto& per_case : named)
    for (const PlannedCase& r : per_case) {
      md << " " << planner::to_string(r.plan.status) << (r.metrics.success ? "" : " (fail)")
         << " |";
      csv << "," << planner::to_string(r.plan.status);
    }
  md << "\n\n";
  csv << "\n";

  md << "Success over " << c.random_cases << " random cases (seed " << c.seed
     << "; start uniform in Omega_0, target = FK of a uniform posture; success = reached within "
     << c.tolerances.target_m << " m, within the joint limits, no branch jump):\n\n"
     << "| Planner | Successes | Rate | 95 % interval (Wilson) | Median time (s) | "
        "Avg f_e | Max f_e | Cartesian length (m) | Joint length (rad) | Statuses |\n"
     << "|---|---:|---:|---|---:|---:|---:|---:|---:|---|\n";
  csv << "\nplanner,random_cases,successes,rate,wilson_low,wilson_high,median_time_s,"
         "mean_avg_f_e,mean_max_f_e,mean_cartesian_length_m,mean_joint_length_rad\n";
  for (PlannerKind k : kAllPlanners) {
    const Tally& t = tally[k];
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

  const bool created = !std::filesystem::exists(dir, ec);
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    return fail(dir.string() + ": cannot create the output folder");
  // Every output staged in `dir` and renamed into place together (path_output.hpp): a run
  // that fails leaves the folder as it was.
  bool written = false;
  struct NewFolder {
    const std::filesystem::path& dir;
    bool created;
    const bool& written;
    ~NewFolder() {
      std::error_code e;
      if (created && !written) std::filesystem::remove(dir, e);  // only when empty
    }
  } new_folder{dir, created, written};
  metadata::ProductFiles files;  // after new_folder: its staged files go first
  auto file = [&](const char* name) { return (dir / name).string(); };
  auto staged = [&](const char* name) { return files.staged_path(file(name)); };
  const std::vector<std::pair<std::string, std::string>> texts = {{"table1.md", md.str()},
                                                                  {"table1.csv", csv.str()},
                                                                  {"cases.csv", cases_csv.str()},
                                                                  {"paths.csv", paths_csv.str()},
                                                                  {"random.csv", random_csv.str()}};
  for (const auto& [name, text] : texts)
    if (Result<void> w = write_text_file(files, file(name.c_str()), text); !w)
      return fail(w.error());
  // Figures: the 2-DoF arm's over its fields' slices (Fig. 5), else 3-D hand paths and f_e
  // profiles (the 4-DoF upper limb, whose fields have no 2-D picture). The scripts read the
  // staged CSVs and write staged PNGs.
  const bool figures = !p.vm.count("no-figures");
  const bool planar = dof == 2 && task == 2;
  auto stage_all = [&](std::initializer_list<const char*> names) -> Result<void> {
    for (const char* n : names)
      if (Result<std::string> st = files.stage(file(n)); !st) return make_error(st.error());
    return {};
  };
  if (figures && planar) {
    for (const auto& [name, field] :
         {std::pair{"tsef_field.csv", &s.tsef_file()}, std::pair{"csef_field.csv", &s.csef_file()}})
      if (Result<void> w = write_text_file(files, file(name), field_csv(*field)); !w)
        return fail(w.error());
    if (Result<void> st = stage_all({"fig5_workspace.png", "fig5_joint_space.png"}); !st)
      return fail(st.error());
    if (Result<void> f = run_figure_script(
            "plot_table1.py",
            {staged("tsef_field.csv"), staged("csef_field.csv"), staged("paths.csv"),
             staged("cases.csv"), staged("fig5_workspace.png"), staged("fig5_joint_space.png")});
        !f)
      return fail(files.in_target_terms(f.error()));
  } else if (figures && task == 3) {
    if (Result<void> st = stage_all({"fig_4dof_hand_paths.png", "fig_4dof_f_e.png"}); !st)
      return fail(st.error());
    if (Result<void> f = run_figure_script(
            "plot_table1_4dof.py", {staged("paths.csv"), staged("cases.csv"),
                                    staged("fig_4dof_hand_paths.png"), staged("fig_4dof_f_e.png")});
        !f)
      return fail(files.in_target_terms(f.error()));
  }
  if (Result<void> done = files.commit(); !done) return fail(done.error());
  written = true;
  const char* figure_files = !figures    ? ""
                             : planar    ? ", fig5_workspace.png, fig5_joint_space.png"
                             : task == 3 ? ", fig_4dof_hand_paths.png, fig_4dof_f_e.png"
                                         : "";
  out << md.str() << "\n"
      << c.random_cases << " random cases x 3 planners in " << num(random_seconds, 2) << " s\n"
      << "wrote " << (dir / "table1.md").string()
      << ", table1.csv, cases.csv, paths.csv, random.csv" << figure_files << " in " << dir.string()
      << "\n";
  return kExitOk;
}

}  // namespace csef::cli
