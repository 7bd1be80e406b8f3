// csef plan CONFIG.ini: plans one case of an experiment config with one planner on the
// config's fields (baked in memory) and writes the path as CSV, HDF5 and a PNG figure.
#include <ostream>

#include "command_line.hpp"
#include "csef/formats/input_file.hpp"
#include "csef/study/experiment_config.hpp"
#include "csef/study/path_output.hpp"
#include "csef/study/plan_session.hpp"

namespace csef::cli {
namespace po = boost::program_options;
using study::PlanCase;
using study::PlannedCase;
using study::PlanSession;

namespace {

// The case to plan: --case NAME, else the config's first, with --start and --target in place
// of the case's (a "custom" case).
Result<PlanCase> plan_case(const po::variables_map& vm, const study::ExperimentConfig& config) {
  PlanCase pc;
  if (vm.count("case")) {
    const std::string name = vm["case"].as<std::string>();
    bool found = false;
    for (const PlanCase& c : config.cases)
      if (c.name == name) pc = c, found = true;
    if (!found) return make_error("--case '" + name + "': no [case." + name + "] in " + config.path);
  } else if (!config.cases.empty()) {
    pc = config.cases.front();
  } else if (!vm.count("start") || !vm.count("target")) {
    return make_error(config.path + " has no [case.*]: give --start and --target");
  }
  // NaN/inf are accepted here on purpose: the planners answer them with InvalidInput.
  for (const char* key : {"start", "target"}) {
    if (!vm.count(key)) continue;
    Result<std::vector<double>> v = parse_coordinate_list(vm[key].as<std::string>());
    if (!v) return make_error(std::string("--") + key + ": " + v.error());
    fields::JointVector j(static_cast<Eigen::Index>(std::min<std::size_t>(v->size(), 7)));
    for (Eigen::Index i = 0; i < j.size(); ++i) j[i] = (*v)[static_cast<std::size_t>(i)];
    if (std::string(key) == "start")
      pc.start = j;
    else
      pc.target = j;
    pc.name = "custom";
  }
  return pc;
}

}  // namespace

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
  if (Result<void> name = formats::check_output_name("--out", p.vm["out"].as<std::string>(),
                                                     formats::OutputName::Prefix);
      !name)
    return fail(name.error());
  Result<planner::Method> kind = study::parse_planner(p.vm["planner"].as<std::string>());
  if (!kind) return fail("--planner: " + kind.error());
  Result<study::ExperimentConfig> config = study::load_experiment_config(p.vm["config"].as<std::string>());
  if (!config) return fail(config.error());

  Result<PlanCase> chosen = plan_case(p.vm, *config);
  if (!chosen) return fail(chosen.error());
  const PlanCase& pc = *chosen;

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
  const bool figure = !p.vm.count("no-figure");
  if (plan.size() > 0) {
    const std::string title = std::string(to_string(kind.value())) + " planner, case " + pc.name +
                              ": " + planner::to_string(plan.status);
    if (Result<void> w = study::write_plan_files(prefix, plan, s.dof(), s.task_dim(), figure, title);
        !w)
      return fail(w.error());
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
        << (figure ? ", " + prefix + ".png" : "") << "\n";
  return plan.reached() ? kExitOk : kExitCheckFailed;
}

}  // namespace csef::cli
