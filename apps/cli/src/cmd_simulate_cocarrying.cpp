// csef simulate with a cocarrying config (docs/simulation.md, section 7): every subject x
// object x start trial of the bimanual co-carrying task, planned by the bimanual CSEF
// planner and by the PTP minimum-jerk baseline with the same start and hand targets, run on
// two simulated Pandas with the subject holding the object with both hands. Writes one HDF5
// log per trial and method (groups left/ and right/), summary.csv (one row per trial, method
// and arm), series.csv, summary.md, the paper's Table II as table2.md / table2.csv (mean +-
// sd per subject and arm) and the figures of tools/plot_sim.py.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>

#include <hdf5.h>
#include <hdf5_hl.h>

#include "cmd_simulate_cocarrying.hpp"
#include "csef/cli/cocarrying_config.hpp"
#include "csef/cli/commands.hpp"
#include "csef/cli/path_output.hpp"
#include "csef/fields/rula_optimum.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/job_files.hpp"
#include "hdf5_image.hpp"
#include "number_text.hpp"
#include "sample_stat.hpp"
#include "sim_figures.hpp"
#include "trial_log_file.hpp"

namespace csef::cli {

namespace {

// The paper's Table II (section V-B): mean and sd of the average ergonomic score per
// subject, method and arm, for the side-by-side table.
struct PaperRow {
  const char* subject;
  double csef[2][2];  // [arm][mean, sd]
  double ptp[2][2];
};
constexpr PaperRow kTable2[] = {{"S1", {{2.66, 0.13}, {2.36, 0.04}}, {{2.81, 0.21}, {2.50, 0.06}}},
                                {"S2", {{2.87, 0.14}, {2.08, 0.07}}, {{2.89, 0.10}, {2.14, 0.03}}}};

// One trial's logs, an arm per group, as HDF5 (built in memory, then staged and renamed
// into place).
Result<void> write_cocarrying_log(const std::string& path, const sim::CocarryingResult& r,
                                  const std::string& trial, const char* method) {
  const hsize_t n = r.hand_distance.size();
  std::vector<double> force(3 * n);
  for (hsize_t k = 0; k < n; ++k)
    for (int j = 0; j < 3; ++j) force[3 * k + static_cast<hsize_t>(j)] = r.object_force[k](j);
  Result<std::string> image = build_hdf5_image(
      [&](hid_t f) {
        bool ok = true;
        for (int i = 0; i < 2 && ok; ++i) {
          const hid_t g = create_group(f, i == 0 ? "left" : "right");
          ok = write_trial_log(g, r.arm[static_cast<std::size_t>(i)].log, LogFrame::World);
          if (g >= 0) ok = H5Gclose(g) >= 0 && ok;
        }
        return ok &&
               write_double_dataset(f, "hand_distance", r.hand_distance.data(), n, 1, "m",
                                    "executed distance between the hands") &&
               write_double_dataset(f, "object_force", force.data(), n, 3, "N",
                                    "object spring force on the left end effector, world frame") &&
               H5LTset_attribute_string(f, "/", "trial", trial.c_str()) >= 0 &&
               H5LTset_attribute_string(f, "/", "method", method) >= 0 &&
               H5LTset_attribute_string(f, "/", "plan_status", r.plan_status.c_str()) >= 0 &&
               H5LTset_attribute_double(f, "/", "d_task_m", &r.d_task, 1) >= 0;
      },
      path);
  if (!image) return make_error(image.error());
  return write_text_file(path, *image);
}

// One subject's TSEF solvers (the planner's target postures; no bake needed) and, later,
// its baked fields.
struct SubjectFields {
  runtime::AnyGrid grid[2];
  std::unique_ptr<fields::TsefSolver> ik[2];
};

Result<SubjectFields> subject_solvers(const CocarryingSubject& subject) {
  const baker::BakeJob& job = subject.field;
  SubjectFields sf;
  // Winter's shoulder width, 0.259 of the height (Winter 2009, fig. 4.1).
  const double half_width = 0.5 * 0.259 * job.subject.height;
  for (fields::Side side : job.arms) {
    const int i = side == fields::Side::Left ? 0 : 1;
    Result<fields::ArmModel> model = baker::arm_model(job, side);
    if (!model) return make_error(subject.field.path + ": " + model.error());
    const auto* arm = std::get_if<fields::UpperLimb4>(&*model);
    if (!arm) return make_error(subject.field.path + ": not an upper_limb4 arm");
    // The target postures: least weighted distance to q_opt (the paper's bimanual problem),
    // q_opt the assessor's optimum when the region is the assessor's.
    fields::JointVector q_opt = job.csef.region.center;
    if (job.assessor) {
      Result<fields::JointVector> q =
          fields::assessor_optimum(*arm, arm->info().lower, arm->info().upper, job.assessor->rula);
      if (!q) return make_error(subject.field.path + ": q_opt from the assessor: " + q.error());
      q_opt = *q;
    }
    fields::TsefDefinition def;
    def.model = *model;
    def.field.region = fields::Region::point(q_opt);
    def.field.weights = job.csef.weights;
    def.p0 = Eigen::Vector3d(0.0, i == 0 ? half_width : -half_width, 0.0);
    sf.ik[i] = std::make_unique<fields::TsefSolver>(def);
    if (!sf.ik[i]->ok()) return make_error(subject.field.path + ": " + sf.ik[i]->error());
  }
  if (!sf.ik[0] || !sf.ik[1]) return make_error(subject.field.path + ": needs arm = both");
  return sf;
}

Result<void> bake_fields(const CocarryingSubject& subject, int grid_points, SubjectFields& sf) {
  baker::BakeJob job = subject.field;
  if (grid_points > 0) job.points.assign(4, grid_points);
  baker::BakeOptions bo;
  bo.quiet = true;
  Result<std::vector<metadata::BakeProduct>> baked = metadata::csef_job_files(job, "", bo);
  if (!baked) return make_error(subject.field.path + ": " + baked.error());
  for (const metadata::BakeProduct& p : *baked) {
    Result<runtime::AnyGrid> any = formats::to_runtime_grid(p.file);
    if (!any) return make_error(subject.field.path + ": " + any.error());
    if (!any->as<4>()) return make_error(subject.field.path + ": the CSEF grid is not 4-D");
    sf.grid[p.side == fields::Side::Left ? 0 : 1] = std::move(*any);
  }
  if (!sf.grid[0].as<4>() || !sf.grid[1].as<4>())
    return make_error(subject.field.path + ": needs arm = both");
  return {};
}

}  // namespace

int run_simulate_cocarrying(const std::string& config_path, const std::filesystem::path& dir,
                            bool figures, std::ostream& out, std::ostream& err) {
  auto fail = [&](const std::string& line) {
    err << "csef simulate: " << line << "\n";
    return kExitBadInput;
  };
  Result<CocarryingConfig> config = load_cocarrying_config(config_path);
  if (!config) return fail(config.error());
  const CocarryingConfig& c = *config;
  // Every subject's arms and every start posture before anything is baked or written.
  std::vector<SubjectFields> subject_data;
  std::vector<std::array<sim::Vector4, 2>> start_postures;  // subject x object x start
  for (const CocarryingSubject& subject : c.subjects) {
    Result<SubjectFields> sf = subject_solvers(subject);
    if (!sf) return fail(sf.error());
    for (const CocarryingObject& object : c.objects)
      for (const CocarryingStart& start : c.starts) {
        Result<std::array<sim::Vector4, 2>> q0 = sim::cocarrying_start(
            *sf->ik[0], *sf->ik[1], start.center, object.width, start.tilt, start.turn, start.q);
        if (!q0)
          return fail(subject.name + "_" + object.name + "_" + start.name + ": " + q0.error());
        start_postures.push_back(*q0);
      }
    subject_data.push_back(std::move(*sf));
  }
  std::error_code ec;
  std::filesystem::create_directories(dir / "trials", ec);
  if (ec || !std::filesystem::is_directory(dir / "trials"))
    return fail(dir.string() + ": cannot create the output folder");

  struct Row {
    sim::TrialSummary s;
    std::string subject, object, start, arm;
    double d_task, coupling_plan, coupling_exec, object_force;
  };
  std::vector<Row> rows;
  std::ostringstream series;
  series << "trial,subject,method,time,surrogate,f_e,hand_x,hand_y,hand_z\n";
  std::size_t next_start = 0;
  for (std::size_t si = 0; si < c.subjects.size(); ++si) {
    const CocarryingSubject& subject = c.subjects[si];
    SubjectFields* sf = &subject_data[si];
    if (Result<void> b = bake_fields(subject, c.grid_points, *sf); !b) return fail(b.error());
    const runtime::Grid<4>& gl = *sf->grid[0].as<4>();
    const runtime::Grid<4>& gr = *sf->grid[1].as<4>();
    for (const CocarryingObject& object : c.objects) {
      for (const CocarryingStart& start : c.starts) {
        sim::CocarryingSpec spec = c.base;
        spec.subject = subject.name;
        spec.name = subject.name + "_" + object.name + "_" + start.name;
        spec.world_from_torso = Eigen::Isometry3d::Identity();
        spec.world_from_torso.translation() = subject.torso;
        spec.world_from_torso.linear() =
            Eigen::AngleAxisd(subject.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        spec.human.body_mass = subject.body_mass;
        spec.object_depth = object.depth;
        spec.plant.hand_load = 0.5 * object.human_share * object.mass * 9.81;
        spec.q_start_left = start_postures[next_start][0];
        spec.q_start_right = start_postures[next_start][1];
        ++next_start;
        spec.target_left = c.target + Eigen::Vector3d(0.0, 0.5 * object.width, 0.0);
        spec.target_right = c.target - Eigen::Vector3d(0.0, 0.5 * object.width, 0.0);
        for (sim::Method m : {sim::Method::Csef, sim::Method::Ptp}) {
          Result<sim::CocarryingResult> r =
              sim::run_cocarrying_trial(gl, *sf->ik[0], gr, *sf->ik[1], spec, m);
          if (!r) return fail(r.error());
          const std::string file = spec.name + "_" + sim::to_string(m) + ".h5";
          if (auto w = write_cocarrying_log((dir / "trials" / file).string(), *r, spec.name,
                                            sim::to_string(m));
              !w)
            return fail(w.error());
          for (int i = 0; i < 2; ++i) {
            const sim::TrialResult& a = r->arm[static_cast<std::size_t>(i)];
            const sim::TrialLog& log = a.log;
            for (std::size_t k = 0; k < log.ticks(); k += 20)
              series << a.summary.name << "," << subject.name << "," << sim::to_string(m) << ","
                     << log.time[k] << "," << log.surrogate[k] << "," << log.f_e[k] << ","
                     << log.hand[k].x() << "," << log.hand[k].y() << "," << log.hand[k].z() << "\n";
            rows.push_back({a.summary, subject.name, object.name, start.name,
                            i == 0 ? "left" : "right", r->d_task, r->max_planned_coupling_error,
                            r->max_executed_coupling_error, r->peak_object_force});
          }
          out << spec.name << " " << sim::to_string(m) << ": plan " << r->plan_status
              << ", mean RULA surrogate left " << num(r->arm[0].summary.mean_surrogate, 3)
              << " right " << num(r->arm[1].summary.mean_surrogate, 3) << ", hand distance error "
              << num(1000 * r->max_executed_coupling_error, 1) << " mm\n";
        }
      }
    }
  }

  // summary.csv: the other scenarios' columns (tools/plot_sim.py reads them), then ours.
  std::ostringstream csv;
  csv << "trial,subject,method,plan_status,ok,plan_duration_s,mean_rula_surrogate,mean_rula,"
         "mean_f_e,rmse_q1,rmse_q2,rmse_q3,rmse_q4,effort_N2m2s,peak_force_N,max_torque_Nm,"
         "max_torque_rate_Nm_s,final_hand_error_m,sim_time_s,wall_time_s,arm,object,start,"
         "d_task_m,max_coupling_error_planned_m,max_coupling_error_executed_m,"
         "peak_object_force_N\n";
  double wall = 0, simulated = 0;
  for (const Row& w : rows) {
    const sim::TrialSummary& s = w.s;
    csv << s.name << "," << w.subject << "," << sim::to_string(s.method) << "," << s.plan_status
        << "," << (s.ok ? 1 : 0) << "," << s.plan_duration << "," << s.mean_surrogate << ","
        << s.mean_rula << "," << s.mean_f_e << "," << s.rmse(0) << "," << s.rmse(1) << ","
        << s.rmse(2) << "," << s.rmse(3) << "," << s.effort << "," << s.peak_force << ","
        << s.max_torque << "," << s.max_torque_rate << "," << s.final_hand_error << ","
        << s.sim_time << "," << s.wall_time << "," << w.arm << "," << w.object << "," << w.start
        << "," << w.d_task << "," << w.coupling_plan << "," << w.coupling_exec << ","
        << w.object_force << "\n";
    wall += s.wall_time;
    if (w.arm == "left") simulated += s.sim_time;
  }
  if (auto w = write_text_file((dir / "summary.csv").string(), csv.str()); !w)
    return fail(w.error());
  if (auto w = write_text_file((dir / "series.csv").string(), series.str()); !w)
    return fail(w.error());

  // Per subject, arm and method: the statistics over the object x start trials.
  std::vector<std::string> subjects;
  for (const Row& w : rows)
    if (std::find(subjects.begin(), subjects.end(), w.subject) == subjects.end())
      subjects.push_back(w.subject);
  std::map<std::string, std::map<std::string, SampleStat>> st;  // "S1/left/csef" -> measure
  double worst_plan = 0, worst_exec = 0, peak_object = 0;
  for (const Row& w : rows) {
    auto& m = st[w.subject + "/" + w.arm + "/" + sim::to_string(w.s.method)];
    m["score"].v.push_back(w.s.mean_surrogate);
    m["rula"].v.push_back(w.s.mean_rula);
    m["f_e"].v.push_back(w.s.mean_f_e);
    for (int j = 0; j < 4; ++j) m["rmse" + std::to_string(j)].v.push_back(w.s.rmse(j));
    m["effort"].v.push_back(w.s.effort);
    m["force"].v.push_back(w.s.peak_force);
    m["tau"].v.push_back(w.s.max_torque);
    m["rate"].v.push_back(w.s.max_torque_rate);
    m["final"].v.push_back(w.s.final_hand_error);
    if (w.s.method == sim::Method::Csef) worst_plan = std::max(worst_plan, w.coupling_plan);
    worst_exec = std::max(worst_exec, w.coupling_exec);
    peak_object = std::max(peak_object, w.object_force);
  }
  const std::size_t per_cell = rows.empty() ? 0 : rows.size() / (4 * subjects.size());
  std::ostringstream t2md, t2csv;
  t2md << "# Co-carrying: average ergonomic score (mean +- sd)\n\n"
       << "As the paper's Table II: per subject, method and arm, over the " << per_cell
       << " object x start trials. Score: the time average over the motion of the continuous "
          "RULA surrogate of the executed arm posture. Reduction = (PTP - CSEF) / PTP of the "
          "means.\n\n"
       << "| subject | method | left, ours | right, ours | left, paper | right, paper |\n"
       << "| --- | --- | --- | --- | --- | --- |\n";
  t2csv << "subject,method,arm,mean,sd,n,paper_mean,paper_sd\n";
  std::ostringstream red;
  red << "\n| subject | arm | reduction, ours (%) | reduction, paper (%) |\n| --- | --- | --- | "
         "--- |\n";
  for (const std::string& subj : subjects) {
    const PaperRow* paper = nullptr;
    for (const PaperRow& p : kTable2)
      if (subj == p.subject) paper = &p;
    for (sim::Method m : {sim::Method::Csef, sim::Method::Ptp}) {
      const bool csef = m == sim::Method::Csef;
      t2md << "| " << subj << " | " << (csef ? "CSEF-based" : "Point-to-Point");
      for (const char* arm : {"left", "right"}) {
        const SampleStat& s = st[subj + "/" + arm + "/" + sim::to_string(m)]["score"];
        t2md << " | " << s.pm(2);
        t2csv << subj << "," << sim::to_string(m) << "," << arm << "," << s.mean() << "," << s.sd()
              << "," << s.v.size();
        const int a = std::string(arm) == "left" ? 0 : 1;
        if (paper) {
          const double(&v)[2] = csef ? paper->csef[a] : paper->ptp[a];
          t2csv << "," << v[0] << "," << v[1] << "\n";
        } else {
          t2csv << ",,\n";
        }
      }
      for (int a = 0; a < 2; ++a) {
        if (paper) {
          const double(&v)[2] = csef ? paper->csef[a] : paper->ptp[a];
          t2md << " | " << num(v[0], 2) << " +- " << num(v[1], 2);
        } else {
          t2md << " | -";
        }
      }
      t2md << " |\n";
    }
    for (int a = 0; a < 2; ++a) {
      const std::string arm = a == 0 ? "left" : "right";
      const double x = st[subj + "/" + arm + "/csef"]["score"].mean();
      const double y = st[subj + "/" + arm + "/ptp"]["score"].mean();
      red << "| " << subj << " | " << arm << " | " << num(y > 0 ? 100.0 * (y - x) / y : 0.0, 2)
          << " | ";
      if (paper)
        red << num(100.0 * (paper->ptp[a][0] - paper->csef[a][0]) / paper->ptp[a][0], 2);
      else
        red << "-";
      red << " |\n";
    }
  }
  t2md << red.str();
  if (auto w = write_text_file((dir / "table2.md").string(), t2md.str()); !w)
    return fail(w.error());
  if (auto w = write_text_file((dir / "table2.csv").string(), t2csv.str()); !w)
    return fail(w.error());

  std::ostringstream md;
  md << "# cocarrying (" << rows.size() / 4 << " trials x 2 methods x 2 arms)\n\n"
     << "Mean +- sd over the trials per subject, arm and method. Score: time average of the "
        "continuous RULA surrogate over the motion. RMSE: planned vs executed human joints "
        "(rad). Effort proxy: integral of the squared human joint torques (N^2 m^2 s).\n\n"
     << "| subject | arm | method | score | RULA | f_e | RMSE q1 | RMSE q2 | RMSE q3 | RMSE q4 | "
        "effort | peak force (N) | max tau (Nm) | max dtau/dt (Nm/s) | final hand error (m) |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
        "--- |\n";
  for (const std::string& subj : subjects)
    for (const char* arm : {"left", "right"})
      for (sim::Method m : {sim::Method::Csef, sim::Method::Ptp}) {
        auto& x = st[subj + "/" + arm + "/" + sim::to_string(m)];
        md << "| " << subj << " | " << arm << " | " << sim::to_string(m) << " | " << x["score"].pm()
           << " | " << x["rula"].pm() << " | " << x["f_e"].pm() << " | " << x["rmse0"].pm() << " | "
           << x["rmse1"].pm() << " | " << x["rmse2"].pm() << " | " << x["rmse3"].pm() << " | "
           << x["effort"].pm(1) << " | " << x["force"].pm(1) << " | " << x["tau"].pm(2) << " | "
           << x["rate"].pm(0) << " | " << x["final"].pm(3) << " |\n";
      }
  md << red.str() << "\nGrasp distance: the CSEF plans hold it within " << num(1000 * worst_plan, 3)
     << " mm, the executed hands within " << num(1000 * worst_exec, 1) << " mm; peak object force "
     << num(peak_object, 1) << " N.\n\nSimulated " << num(simulated, 1)
     << " s (two Pandas, two arms) in " << num(wall, 1) << " s of wall time (real-time factor "
     << num(wall > 0 ? simulated / wall : 0.0, 1) << ").\n";
  if (auto w = write_text_file((dir / "summary.md").string(), md.str()); !w) return fail(w.error());
  out << red.str().substr(1) << "wrote " << (dir / "table2.md").string() << ", "
      << (dir / "table2.csv").string() << ", " << (dir / "summary.md").string() << ", "
      << (dir / "summary.csv").string() << ", " << rows.size() / 2 << " logs in "
      << (dir / "trials").string() << "\n";

  if (figures) {
    if (Result<void> fig = draw_sim_figures(dir, out); !fig) return fail(fig.error());
  }
  return kExitOk;
}

}  // namespace csef::cli
