// csef simulate CONFIG --out DIR: the paper's HRC tasks (section V-B) replayed in closed-loop
// simulation (docs/simulation.md) -- every subject x start (x workpiece) trial planned by the
// CSEF planner and by the PTP minimum-jerk baseline with identical start and target, executed
// by the Panda impedance controller with the simulated human holding the handle. Writes one
// HDF5 log per trial and method, the summary (CSV, Markdown: Table II-like mean +- sd per
// subject and arm) and the figures (tools/plot_sim.py).
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <sstream>

#include <hdf5.h>
#include <hdf5_hl.h>

#include "cmd_simulate_cocarrying.hpp"
#include "command_line.hpp"
#include "csef/baker/bake_job.hpp"
#include "csef/cli/cocarrying_config.hpp"
#include "csef/cli/path_output.hpp"
#include "csef/cli/sim_config.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/job_files.hpp"
#include "csef/sim/trial.hpp"
#include "hdf5_image.hpp"
#include "number_text.hpp"
#include "sample_stat.hpp"
#include "sim_figures.hpp"
#include "trial_log_file.hpp"

namespace csef::cli {
namespace po = boost::program_options;

namespace {

// One trial's log as HDF5 (built in memory, then staged and renamed into place).
Result<void> write_log(const std::string& path, const sim::TrialResult& r) {
  const sim::TrialSummary& s = r.summary;
  Result<std::string> image = build_hdf5_image(
      [&](hid_t f) {
        return write_trial_log(f, r.log, LogFrame::RobotBase) &&
               H5LTset_attribute_string(f, "/", "trial", s.name.c_str()) >= 0 &&
               H5LTset_attribute_string(f, "/", "method", sim::to_string(s.method)) >= 0 &&
               H5LTset_attribute_string(f, "/", "plan_status", s.plan_status.c_str()) >= 0;
      },
      path);
  if (!image) return make_error(image.error());
  return write_text_file(path, *image);
}

}  // namespace

int run_simulate(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("config", po::value<std::string>()->required(),
                     "simulation config (configs/sim_*.ini)")(
      "out", po::value<std::string>()->required(), "output folder (created)")(
      "no-figures", "write no PNG (no python3 needed)");
  po::positional_options_description pos;
  pos.add("config", 1);
  ParsedCommand p = parse_command("simulate", args, desc, pos, "CONFIG.ini --out DIR", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  auto fail = [&](const std::string& line) {
    err << "csef simulate: " << line << "\n";
    return kExitBadInput;
  };
  // The bimanual co-carrying scenario has its own config and outputs.
  if (is_cocarrying_config(p.vm["config"].as<std::string>()))
    return run_simulate_cocarrying(p.vm["config"].as<std::string>(), p.vm["out"].as<std::string>(),
                                   !p.vm.count("no-figures"), out, err);
  Result<SimConfig> config = load_sim_config(p.vm["config"].as<std::string>());
  if (!config) return fail(config.error());
  const SimConfig& c = *config;
  const std::filesystem::path dir = p.vm["out"].as<std::string>();
  std::error_code ec;
  std::filesystem::create_directories(dir / "trials", ec);
  if (ec || !std::filesystem::is_directory(dir / "trials"))
    return fail(dir.string() + ": cannot create the output folder");

  std::vector<sim::TrialSummary> summaries;
  std::ostringstream series;  // downsampled curves for the figures
  series << "trial,subject,method,time,surrogate,f_e,hand_x,hand_y,hand_z\n";
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const SimSubject& subject : c.subjects) {
    baker::BakeJob job = subject.field;
    const int dof = c.planar_human ? 2 : 4;
    if (c.grid_points > 0) job.points.assign(dof, c.grid_points);
    baker::BakeOptions bo;
    bo.quiet = true;
    Result<std::vector<metadata::BakeProduct>> baked = metadata::csef_job_files(job, "", bo);
    if (!baked) return fail(subject.field.path + ": " + baked.error());
    Result<runtime::AnyGrid> any = formats::to_runtime_grid(baked->front().file);
    if (!any) return fail(subject.field.path + ": " + any.error());
    const runtime::Grid<4>* grid = any->as<4>();
    const runtime::Grid<2>* grid2 = any->as<2>();
    if (c.planar_human ? !grid2 : !grid)
      return fail(subject.field.path + ": the CSEF grid is not " + std::to_string(dof) + "-D");
    Result<fields::ArmModel> model = baker::arm_model(job, job.arms.front());
    if (!model) return fail(subject.field.path + ": " + model.error());
    // The 2-DoF human's segments come from its height (a planar2 field is not sized).
    std::optional<fields::UpperLimb4> sized;
    if (c.planar_human) {
      fields::Subject body;
      body.height = subject.height;
      Result<fields::UpperLimb4> a = fields::UpperLimb4::from_subject(body);
      if (!a) return fail(subject.name + ": " + a.error());
      sized = *a;
    }
    const auto* arm = c.planar_human ? &*sized : std::get_if<fields::UpperLimb4>(&*model);
    if (!arm) return fail(subject.field.path + ": not an upper_limb4 arm");
    const std::string side = job.arms.front() == fields::Side::Left ? "left" : "right";

    for (const SimStart& start : c.starts) {
      const int n_work = c.scenario == "drilling" ? c.workpieces : 1;
      for (int w = 0; w < n_work; ++w) {
        sim::TrialSpec spec = c.base;
        spec.subject = subject.name;
        spec.arm = *arm;
        spec.q_start = start.q;
        spec.name = subject.name + "_" + start.name;
        spec.human.body_mass = subject.body_mass;
        spec.world_from_shoulder = Eigen::Isometry3d::Identity();
        spec.world_from_shoulder.translation() = subject.shoulder;
        spec.world_from_shoulder.linear() =
            Eigen::AngleAxisd(subject.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        if (c.scenario == "guidance") {
          spec.q_target = c.target;
        } else {
          const Eigen::Vector3d hand =
              c.drill_point + c.drill_spread * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
          Result<sim::Vector4> q = sim::ergonomic_posture(*grid, *arm, hand);
          if (!q)
            return fail(spec.name + ": workpiece " + std::to_string(w + 1) + ": " + q.error());
          spec.q_target = *q;
          spec.name += "_w" + std::to_string(w + 1);
        }
        for (sim::Method m : c.methods) {
          Result<sim::TrialResult> r =
              grid2 ? sim::run_trial(*grid2, spec, m) : sim::run_trial(*grid, spec, m);
          if (!r) return fail(r.error());
          const std::string file = spec.name + "_" + sim::to_string(m) + ".h5";
          if (auto wr = write_log((dir / "trials" / file).string(), *r); !wr)
            return fail(wr.error());
          const sim::TrialLog& log = r->log;
          for (std::size_t k = 0; k < log.ticks(); k += 20)
            series << spec.name << "," << subject.name << "," << sim::to_string(m) << ","
                   << log.time[k] << "," << log.surrogate[k] << "," << log.f_e[k] << ","
                   << log.hand[k].x() << "," << log.hand[k].y() << "," << log.hand[k].z() << "\n";
          r->summary.subject = subject.name + " (" + side + ")";
          summaries.push_back(r->summary);
          out << spec.name << " " << sim::to_string(m) << ": plan " << r->summary.plan_status
              << ", mean RULA surrogate " << num(r->summary.mean_surrogate, 3) << ", peak force "
              << num(r->summary.peak_force, 1) << " N, final hand error "
              << num(1000 * r->summary.final_hand_error, 1) << " mm\n";
        }
      }
    }
  }

  // Per-trial CSV.
  std::ostringstream csv;
  csv << "trial,subject,method,plan_status,ok,plan_duration_s,mean_rula_surrogate,mean_rula,"
         "mean_f_e,rmse_q1,rmse_q2,rmse_q3,rmse_q4,effort_N2m2s,peak_force_N,max_torque_Nm,"
         "max_torque_rate_Nm_s,final_hand_error_m,sim_time_s,wall_time_s\n";
  double wall = 0, simulated = 0;
  for (const auto& s : summaries) {
    csv << s.name << "," << s.subject << "," << sim::to_string(s.method) << "," << s.plan_status
        << "," << (s.ok ? 1 : 0) << "," << s.plan_duration << "," << s.mean_surrogate << ","
        << s.mean_rula << "," << s.mean_f_e << "," << s.rmse(0) << "," << s.rmse(1) << ","
        << s.rmse(2) << "," << s.rmse(3) << "," << s.effort << "," << s.peak_force << ","
        << s.max_torque << "," << s.max_torque_rate << "," << s.final_hand_error << ","
        << s.sim_time << "," << s.wall_time << "\n";
    wall += s.wall_time;
    simulated += s.sim_time;
  }
  if (auto w = write_text_file((dir / "summary.csv").string(), csv.str()); !w)
    return fail(w.error());
  if (auto w = write_text_file((dir / "series.csv").string(), series.str()); !w)
    return fail(w.error());

  // Table II-like Markdown: per subject (and arm), mean +- sd over its trials, per method.
  std::ostringstream md;
  md << "# " << c.scenario << " (" << summaries.size() / c.methods.size() << " trials x "
     << c.methods.size() << " methods)\n\n"
     << "Mean +- sd over the trials. Score: time average of the continuous RULA surrogate over "
        "the motion; reduction = (PTP - CSEF) / PTP of the mean scores. RMSE: planned vs "
        "executed human joints (rad). Effort proxy: integral of the squared human joint "
        "torques.\n\n"
     << "| subject | method | score | RULA | f_e | RMSE q1 | RMSE q2 | RMSE q3 | RMSE q4 | effort "
        "| peak force (N) | max tau (Nm) | max dtau/dt (Nm/s) |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::vector<std::string> order;
  for (const auto& s : summaries)
    if (std::find(order.begin(), order.end(), s.subject) == order.end()) order.push_back(s.subject);
  // Mean score per method, and each other method's reduction against PTP when PTP ran.
  const bool has_ptp =
      std::find(c.methods.begin(), c.methods.end(), sim::Method::Ptp) != c.methods.end();
  auto label = [](sim::Method m) {
    return m == sim::Method::Csef ? "CSEF" : m == sim::Method::Ptp ? "PTP" : "online";
  };
  std::ostringstream reductions;
  std::string rule = "| --- |";
  reductions << "\n| subject |";
  for (sim::Method m : c.methods) {
    reductions << " score " << label(m) << " |";
    rule += " --- |";
  }
  for (sim::Method m : c.methods)
    if (has_ptp && m != sim::Method::Ptp) {
      reductions << (c.methods.size() > 2 ? std::string(" ") + label(m) + " reduction"
                                          : " reduction")
                 << " vs PTP (%) |";
      rule += " --- |";
    }
  reductions << "\n" << rule << "\n";
  for (const std::string& subj : order) {
    std::map<sim::Method, std::map<std::string, SampleStat>> st;
    for (const auto& s : summaries) {
      if (s.subject != subj) continue;
      auto& m = st[s.method];
      m["score"].v.push_back(s.mean_surrogate);
      m["rula"].v.push_back(s.mean_rula);
      m["f_e"].v.push_back(s.mean_f_e);
      for (int j = 0; j < 4; ++j) m["rmse" + std::to_string(j)].v.push_back(s.rmse(j));
      m["effort"].v.push_back(s.effort);
      m["force"].v.push_back(s.peak_force);
      m["tau"].v.push_back(s.max_torque);
      m["rate"].v.push_back(s.max_torque_rate);
    }
    for (sim::Method m : c.methods) {
      auto& x = st[m];
      md << "| " << subj << " | " << sim::to_string(m) << " | " << x["score"].pm() << " | "
         << x["rula"].pm() << " | " << x["f_e"].pm() << " | " << x["rmse0"].pm() << " | "
         << x["rmse1"].pm() << " | " << x["rmse2"].pm() << " | " << x["rmse3"].pm() << " | "
         << x["effort"].pm(1) << " | " << x["force"].pm(1) << " | " << x["tau"].pm(2) << " | "
         << x["rate"].pm(0) << " |\n";
    }
    reductions << "| " << subj << " |";
    for (sim::Method m : c.methods) reductions << " " << num(st[m]["score"].mean(), 3) << " |";
    const double b = st[sim::Method::Ptp]["score"].mean();
    for (sim::Method m : c.methods)
      if (has_ptp && m != sim::Method::Ptp)
        reductions << " " << num(b > 0 ? 100.0 * (b - st[m]["score"].mean()) / b : 0.0, 2) << " |";
    reductions << "\n";
  }
  md << reductions.str() << "\nSimulated " << num(simulated, 1) << " s in " << num(wall, 1)
     << " s of wall time (real-time factor " << num(wall > 0 ? simulated / wall : 0.0, 1) << ").\n";
  if (auto w = write_text_file((dir / "summary.md").string(), md.str()); !w) return fail(w.error());
  out << reductions.str().substr(1) << "wrote " << (dir / "summary.md").string() << ", "
      << (dir / "summary.csv").string() << ", " << summaries.size() << " logs in "
      << (dir / "trials").string() << "\n";

  if (!p.vm.count("no-figures")) {
    if (Result<void> fig = draw_sim_figures(dir, out); !fig) return fail(fig.error());
  }
  return kExitOk;
}

}  // namespace csef::cli
