// csef plan CONFIG.ini: plans one case of an experiment config with one planner on the
// config's fields (baked in memory) and writes the path as CSV, HDF5 and a PNG figure.
#include <ostream>

#include "command_line.hpp"
#include "csef/cli/experiment_config.hpp"
#include "csef/cli/figure_script.hpp"
#include "csef/cli/parse.hpp"
#include "csef/cli/path_output.hpp"
#include "csef/cli/plan_session.hpp"

namespace csef::cli {
namespace po = boost::program_options;

int run_plan(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("config", po::value<std::string>()->required(),
                     "experiment config (.ini, e.g. configs/table1_2dof.ini)")(
      "planner", po::value<std::string>()->default_value("csef"),
      "csef (Case 2), tsef (A* baseline) or ptp (min-jerk line)")(
      "case", po::value<std::string>(), "the config's case to plan (default: the first)")(
      "start", po::value<std::string>(),
      "start posture q0 (rad, comma-separated), instead of the case's")(
      "target", po::value<std::string>(),
      "target point (m, task frame, comma-separated), instead of the case's")(
      "out", po::value<std::string>()->default_value("plan"),
      "output prefix: PREFIX.csv, PREFIX.h5, PREFIX.png")("no-figure",
                                                          "write no PNG (no python3 needed)");
  po::positional_options_description pos;
  pos.add("config", 1);
  ParsedCommand p =
      parse_command("plan", args, desc, pos,
                    "CONFIG.ini [--planner csef|tsef|ptp] [--case NAME] [--out PREFIX]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  auto fail = [&](const std::string& line) {
    err << "csef plan: " << line << "\n";
    return kExitBadInput;
  };
  Result<PlannerKind> kind = parse_planner(p.vm["planner"].as<std::string>());
  if (!kind) return fail("--planner: " + kind.error());
  Result<ExperimentConfig> config = load_experiment_config(p.vm["config"].as<std::string>());
  if (!config) return fail(config.error());

  PlanCase pc;
  if (p.vm.count("case")) {
    const std::string name = p.vm["case"].as<std::string>();
    bool found = false;
    for (const PlanCase& c : config->cases)
      if (c.name == name) pc = c, found = true;
    if (!found) return fail("--case '" + name + "': no [case." + name + "] in " + config->path);
  } else if (!config->cases.empty()) {
    pc = config->cases.front();
  } else if (!p.vm.count("start") || !p.vm.count("target")) {
    return fail(config->path + " has no [case.*]: give --start and --target");
  }
  // NaN/inf are accepted here on purpose: the planners answer them with InvalidInput.
  for (const char* key : {"start", "target"}) {
    if (!p.vm.count(key)) continue;
    Result<std::vector<double>> v = parse_coordinate_list(p.vm[key].as<std::string>());
    if (!v) return fail(std::string("--") + key + ": " + v.error());
    fields::JointVector j(static_cast<Eigen::Index>(std::min<std::size_t>(v->size(), 7)));
    for (Eigen::Index i = 0; i < j.size(); ++i) j[i] = (*v)[static_cast<std::size_t>(i)];
    if (std::string(key) == "start")
      pc.start = j;
    else
      pc.target = j;
    pc.name = "custom";
  }

  Result<std::unique_ptr<PlanSession>> session = PlanSession::create(config.value(), true);
  if (!session) return fail(session.error());
  PlanSession& s = *session.value();
  if (pc.start.size() != s.dof())
    return fail("start posture has " + std::to_string(pc.start.size()) + " joints, the arm " +
                std::to_string(s.dof()));
  if (pc.target.size() != s.task_dim())
    return fail("target has " + std::to_string(pc.target.size()) + " coordinates, need " +
                std::to_string(s.task_dim()));
  const PlannedCase r = s.run(kind.value(), pc.start, pc.target, 1);
  const planner::Plan& plan = r.plan;
  if (plan.status == planner::PlanStatus::InvalidInput)
    return fail(std::string(to_string(kind.value())) + " planner: invalid input: " + plan.message);

  const std::string prefix = p.vm["out"].as<std::string>();
  if (plan.size() > 0) {
    // CSV, HDF5 and figure all staged, then renamed into place together (path_output.hpp).
    metadata::ProductFiles files;
    if (Result<void> w = write_path_csv(files, prefix + ".csv", plan, s.dof(), s.task_dim()); !w)
      return fail(w.error());
    if (Result<void> w = write_path_hdf5(files, prefix + ".h5", plan, s.dof(), s.task_dim()); !w)
      return fail(w.error());
    if (!p.vm.count("no-figure")) {
      Result<std::string> png = files.stage(prefix + ".png");
      if (!png) return fail(png.error());
      // The script reads the staged CSV (the other outputs are not in place yet).
      Result<void> fig = run_figure_script(
          "plot_plan.py", {files.staged_path(prefix + ".csv"), png.value(), std::to_string(s.dof()),
                           std::to_string(s.task_dim()),
                           std::string(to_string(kind.value())) + " planner, case " + pc.name +
                               ": " + planner::to_string(plan.status)});
      if (!fig) return fail(files.in_target_terms(fig.error()));
    }
    if (Result<void> c = files.commit(); !c) return fail(c.error());
  }
  const planner::PathMetrics& m = r.metrics;
  out << to_string(kind.value()) << " planner, case " << pc.name << ": "
      << planner::to_string(plan.status) << (plan.message.empty() ? "" : " (" + plan.message + ")")
      << "\n  waypoints " << plan.size() << ", iterations " << plan.iterations << ", "
      << plan.wall_time_s * 1e3 << " ms\n  f_e avg " << m.avg_f_e << " max " << m.max_f_e
      << " (analytic CSEF), Cartesian length " << m.cartesian_length << " m, joint length "
      << m.joint_length << " rad, final error " << m.final_error_m << " m, success "
      << (m.success ? "yes" : "no") << "\n";
  if (plan.size() > 0)
    out << "  wrote " << prefix << ".csv, " << prefix << ".h5"
        << (p.vm.count("no-figure") ? "" : ", " + prefix + ".png") << "\n";
  return plan.reached() ? kExitOk : kExitCheckFailed;
}

}  // namespace csef::cli
