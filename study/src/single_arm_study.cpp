// Guidance and drilling: one Panda, one arm (docs/simulation.md, section 5).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <sstream>
#include <string_view>
#include <vector>

#include "activation_table.hpp"
#include "behaviour_table.hpp"
#include "csef/baker/bake_job.hpp"
#include "csef/baker/baked_grid.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/sim/arm26_muscles.hpp"
#include "csef/sim/sagittal_arm.hpp"
#include "csef/sim/trial.hpp"
#include "csef/study/number_text.hpp"
#include "csef/study/paired_comparison.hpp"
#include "csef/study/path_output.hpp"
#include "csef/study/simulation.hpp"
#include "csef/study/statistics.hpp"
#include "score_course_table.hpp"
#include "sim_figures.hpp"
#include "behaviour_table.hpp"
#include "single_arm_trials.hpp"
#include "trial_log_file.hpp"

namespace csef::study {
// The file's own names, apart from the other studies' (a unity build compiles them as one).
namespace single_arm {
namespace {

namespace fs = std::filesystem;

// A subject's baked CSEF and its arm, shared by all of its trials.
struct SubjectSetup {
  runtime::AnyGrid any;
  const runtime::Grid<4>* grid = nullptr;   // the 4-DoF human
  const runtime::Grid<2>* grid2 = nullptr;  // the 2-DoF human (human.model = planar2)
  fields::UpperLimb4 arm;
  std::string side;  // "left" or "right"
};

Result<SubjectSetup> setup_subject(const SimConfig& c, const SimSubject& subject) {
  baker::BakeJob job = subject.field;
  const int dof = c.planar_human ? 2 : 4;
  if (c.grid_points > 0) job.points.assign(dof, c.grid_points);
  baker::BakeOptions bo;
  bo.quiet = true;
  // Baked in memory straight to the runtime grid (no file image in between).
  Result<std::vector<baker::CsefArmBake>> baked = baker::bake_csef_job(job, bo);
  // The bake's errors name the config already.
  if (!baked) return make_error(baked.error());
  Result<runtime::AnyGrid> any = baker::to_runtime_grid(baked->front().field);
  if (!any) return make_error(subject.field.path + ": " + any.error());
  SubjectSetup s;
  s.any = std::move(*any);
  s.grid = s.any.as<4>();
  s.grid2 = s.any.as<2>();
  if (c.planar_human ? !s.grid2 : !s.grid)
    return make_error(subject.field.path + ": the CSEF grid is not " + std::to_string(dof) + "-D");
  Result<fields::ArmModel> model = baker::arm_model(job, job.arms.front());
  if (!model) return make_error(subject.field.path + ": " + model.error());
  if (c.planar_human) {
    // The 2-DoF human's segments come from its height (a planar2 field is not sized).
    fields::Subject body;
    body.height = subject.height;
    Result<fields::UpperLimb4> a = fields::UpperLimb4::from_subject(body);
    if (!a) return make_error(subject.name + ": " + a.error());
    s.arm = *a;
  } else {
    const auto* arm = fields::model_as<fields::UpperLimb4>(*model);
    if (!arm) return make_error(subject.field.path + ": not an upper_limb4 arm");
    s.arm = *arm;
  }
  s.side = job.arms.front() == fields::Side::Left ? "left" : "right";
  return s;
}

// What every trial of `subject` from `start` shares (the task's target is set by the caller).
sim::TrialSpec trial_spec(const SimConfig& c, std::size_t index, const SimStart& start,
                          const fields::UpperLimb4& arm) {
  const SimSubject& subject = c.subjects[index];
  sim::TrialSpec spec = c.base;
  sim::apply_behaviour(sim::draw_behaviour(c.population, static_cast<int>(index)), spec.human,
                       spec.plant.intent);
  spec.subject = subject.name;
  spec.arm = arm;
  spec.q_start = start.q;
  spec.name = subject.name + "_" + start.name;
  spec.human.body_mass = subject.body_mass;
  // The reported score with the inputs Omega was built with (force, muscle use, ...).
  if (subject.field.assessor) spec.design.rula = subject.field.assessor->rula;
  spec.world_from_shoulder = Eigen::Isometry3d::Identity();
  spec.world_from_shoulder.translation() = subject.shoulder;
  spec.world_from_shoulder.linear() =
      Eigen::AngleAxisd(subject.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return spec;
}

// The trials' outputs as they accumulate.
struct Campaign {
  std::vector<sim::TrialSummary> summaries;
  std::ostringstream series;  // downsampled curves for the figures
  bool in_memory = false;     // no logs, no curves, no line per trial (a sensitivity point)
};

// Runs `spec` with each of the config's methods; writes each log, appends the curves and the
// summary, prints a line per method.
Result<void> run_methods(const SimConfig& c, const SubjectSetup& s, const sim::TrialSpec& spec,
                         const fs::path& dir, Campaign& campaign, std::ostream& out) {
  for (sim::Method m : c.methods) {
    Result<sim::TrialResult> r =
        s.grid2 ? sim::run_trial(*s.grid2, spec, m) : sim::run_trial(*s.grid, spec, m);
    if (!r) return make_error(r.error());
    r->summary.subject = spec.subject + " (" + s.side + ")";
    if (campaign.in_memory) {
      campaign.summaries.push_back(r->summary);
      continue;
    }
    const std::string file = spec.name + "_" + sim::to_string(m) + ".h5";
    if (auto wr = write_single_arm_log((dir / "trials" / file).string(), *r); !wr)
      return make_error(wr.error());
    const sim::TrialLog& log = r->log;
    for (std::size_t k = 0; k < log.ticks(); k += 20)
      campaign.series << spec.name << "," << spec.subject << "," << sim::to_string(m) << ","
                      << log.time[k] << "," << log.surrogate[k] << "," << log.f_e[k] << ","
                      << log.hand[k].x() << "," << log.hand[k].y() << "," << log.hand[k].z() << ","
                      << log.time[k] - spec.start_delay << "\n";
    campaign.summaries.push_back(r->summary);
    out << spec.name << " " << sim::to_string(m) << ": plan " << r->summary.plan_status
        << ", mean RULA surrogate " << num(r->summary.mean_surrogate, 3) << ", peak force "
        << num(r->summary.peak_force, 1) << " N, final hand error "
        << num(1000 * r->summary.final_hand_error, 1) << " mm\n";
  }
  return {};
}

// Every subject's field, baked before anything is written. A subject whose every start lies
// in Omega (f_e = 0, a zero gradient) has trials that could not tell the methods apart, and
// the config is refused (docs/simulation.md).
Result<std::vector<SubjectSetup>> setup_subjects(const SimConfig& c) {
  std::vector<SubjectSetup> setups;
  for (const SimSubject& subject : c.subjects) {
    Result<SubjectSetup> s = setup_subject(c, subject);
    if (!s) return make_error(s.error());
    bool outside = false;
    for (const SimStart& start : c.starts)
      outside = outside || (s->grid2 ? s->grid2->sample(sim::planar_from_limb(start.q)).value
                                     : s->grid->sample(start.q).value) > 0.0;
    if (!outside)
      return make_error(c.path + ": subject " + subject.name + ": " + kEveryStartInOmega);
    setups.push_back(std::move(*s));
  }
  return setups;
}

// Every subject x start (x workpiece) trial, in config order.
Result<void> run_trials(const SimConfig& c, const std::vector<SubjectSetup>& setups,
                        const fs::path& dir, Campaign& campaign, std::ostream& out) {
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t si = 0; si < c.subjects.size(); ++si) {
    const SubjectSetup* s = &setups[si];
    for (const SimStart& start : c.starts) {
      const int n_work = c.scenario == "drilling" ? c.workpieces : 1;
      for (int w = 0; w < n_work; ++w) {
        sim::TrialSpec spec = trial_spec(c, si, start, s->arm);
        if (c.scenario == "guidance") {
          spec.q_target = c.target;
        } else {
          const Eigen::Vector3d hand =
              c.drill_point + c.drill_spread * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
          Result<sim::Vector4> q = sim::ergonomic_posture(*s->grid, s->arm, hand, spec.design.rula);
          if (!q)
            return make_error(spec.name + ": workpiece " + std::to_string(w + 1) + ": " +
                              q.error());
          spec.q_target = *q;
          spec.name += "_w" + std::to_string(w + 1);
        }
        if (Result<void> r = run_methods(c, *s, spec, dir, campaign, out); !r) return r;
      }
    }
  }
  return {};
}

// Per-trial CSV.
std::string summary_csv(const std::vector<sim::TrialSummary>& summaries) {
  std::ostringstream csv;
  csv << "trial,subject,method,plan_status,ok,plan_duration_s,mean_rula_surrogate,mean_rula,"
         "mean_f_e,rmse_q1,rmse_q2,rmse_q3,rmse_q4,effort_N2m2s,peak_force_N,max_torque_Nm,"
         "max_torque_rate_Nm_s,final_hand_error_m,sim_time_s,wall_time_s";
  for (std::string_view m : sim::kArm26MuscleNames) csv << ",mean_a_" << m << ",peak_a_" << m;
  csv << ",reserve_time_fraction,f_e_positive_fraction,score_area,half_score_time_s\n";
  for (const auto& s : summaries) {
    csv << s.name << "," << s.subject << "," << sim::to_string(s.method) << "," << s.plan_status
        << "," << (s.ok ? 1 : 0) << "," << s.plan_duration << "," << s.mean_surrogate << ","
        << s.mean_rula << "," << s.mean_f_e << "," << s.rmse(0) << "," << s.rmse(1) << ","
        << s.rmse(2) << "," << s.rmse(3) << "," << s.effort << "," << s.peak_force << ","
        << s.max_torque << "," << s.max_torque_rate << "," << s.final_hand_error << ","
        << s.sim_time << "," << s.wall_time;
    const sim::ActivationSummary& a = s.activation;
    for (std::size_t i = 0; i < sim::kArm26MuscleNames.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      csv << "," << (k < a.mean_activation.size() ? a.mean_activation[k] : 0.0) << ","
          << (k < a.peak_activation.size() ? a.peak_activation[k] : 0.0);
    }
    csv << "," << a.reserve_fraction << "," << s.f_e_positive << "," << s.score_area << ","
        << s.half_time << "\n";
  }
  return csv.str();
}

using MeasureStats = std::map<std::string, SampleStat>;  // measure name -> values over trials

// One subject's statistics per method.
std::map<sim::Method, MeasureStats> subject_stats(const std::vector<sim::TrialSummary>& summaries,
                                                  const std::string& subject) {
  std::map<sim::Method, MeasureStats> st;
  for (const auto& s : summaries) {
    if (s.subject != subject) continue;
    MeasureStats& m = st[s.method];
    m["score"].v.push_back(s.mean_surrogate);
    m["rula"].v.push_back(s.mean_rula);
    m["f_e"].v.push_back(s.mean_f_e);
    m["f_e > 0"].v.push_back(100.0 * s.f_e_positive);
    for (int j = 0; j < 4; ++j) m["rmse" + std::to_string(j)].v.push_back(s.rmse(j));
    m["effort"].v.push_back(s.effort);
    m["force"].v.push_back(s.peak_force);
    m["tau"].v.push_back(s.max_torque);
    m["rate"].v.push_back(s.max_torque_rate);
    // The paper's muscles (section V-B), a muscle of several heads as their mean activation.
    for (const MuscleGroup& g : paper_muscles()) m[g.label].v.push_back(group_activation(s, g));
    m["reserve"].v.push_back(100.0 * s.activation.reserve_fraction);
  }
  return st;
}

// The rows of the activation and time-course tables: per subject and method, its trials.
std::vector<ActivationRow> subject_method_rows(const SimConfig& c,
                                               const std::vector<std::string>& order,
                                               const std::vector<sim::TrialSummary>& summaries) {
  std::vector<ActivationRow> rows;
  for (const std::string& subj : order)
    for (sim::Method m : c.methods) {
      ActivationRow& r = rows.emplace_back();
      r.cells = subj + " | " + sim::to_string(m);
      for (const auto& s : summaries)
        if (s.subject == subj && s.method == m) r.trials.push_back(&s);
    }
  return rows;
}

const char* method_label(sim::Method m) {
  return m == sim::Method::Csef ? "CSEF" : m == sim::Method::Ptp ? "PTP" : "online";
}

// One measure of a trial summary, by the names of subject_stats.
double measure(const sim::TrialSummary& s, const std::string& name) {
  if (name == "score") return s.mean_surrogate;
  for (const MuscleGroup& g : paper_muscles())
    if (name == g.label) return group_activation(s, g);
  return NAN;
}

// The paired comparison of `measure` between PTP and method m over one subject's trials,
// paired by trial name (the same start and target): PTP - m, so a positive difference means
// m is lower.
Result<PairedComparison> paired_against_ptp(const std::vector<sim::TrialSummary>& summaries,
                                            const std::string& subject, sim::Method m,
                                            const std::string& name) {
  std::map<std::string, std::pair<double, double>> pairs;  // trial -> (PTP, m)
  std::map<std::string, int> seen;
  for (const auto& s : summaries) {
    if (s.subject != subject || (s.method != m && s.method != sim::Method::Ptp)) continue;
    auto& p = pairs[s.name];
    (s.method == sim::Method::Ptp ? p.first : p.second) = measure(s, name);
    ++seen[s.name];
  }
  std::vector<double> ptp, other;
  for (const auto& [trial, p] : pairs)
    if (seen[trial] == 2) ptp.push_back(p.first), other.push_back(p.second);
  return compare_paired(ptp, other);
}

// "[lo, hi]" of the score reduction (%) of method m against PTP: the 95 % t interval of the
// paired differences PTP - m over PTP's mean score b, with the Wilcoxon p after it.
std::string reduction_interval(const std::vector<sim::TrialSummary>& summaries,
                               const std::string& subject, sim::Method m, double b) {
  Result<PairedComparison> c = paired_against_ptp(summaries, subject, m, "score");
  if (!c || !c->ci_defined || !(b > 0)) return "- | -";
  return "[" + num(100.0 * c->ci_low / b, 2) + ", " + num(100.0 * c->ci_high / b, 2) + "] | " +
         num(c->p_value, 3);
}

// The paired table of summary.md: per subject and method against PTP, for the score and each
// paper muscle, the mean paired difference PTP - method with its 95 % interval and the
// Wilcoxon signed-rank p.
std::string paired_markdown(const SimConfig& c, const std::vector<std::string>& order,
                            const std::vector<sim::TrialSummary>& summaries) {
  std::vector<std::string> names = {"score"};
  for (const MuscleGroup& g : paper_muscles()) names.push_back(g.label);
  std::ostringstream md;
  md << "\nPaired comparison against PTP (trials paired by start and target): mean of PTP - "
        "method, its 95 % t interval, and the two-sided Wilcoxon signed-rank p (exact); "
        "positive: the method is lower.\n\n| subject | method | n |";
  for (const std::string& n : names) md << " " << n << " |";
  md << "\n| --- | --- | --- |";
  for (std::size_t i = 0; i < names.size(); ++i) md << " --- |";
  md << "\n";
  for (const std::string& subj : order)
    for (sim::Method m : c.methods) {
      if (m == sim::Method::Ptp) continue;
      std::string row, pairs = "0";
      for (const std::string& n : names) {
        Result<PairedComparison> p = paired_against_ptp(summaries, subj, m, n);
        if (!p || !p->ci_defined) {
          row += " - |";
          continue;
        }
        pairs = std::to_string(p->n);
        row += " " + num(p->mean_difference, 3) + " [" + num(p->ci_low, 3) + ", " +
               num(p->ci_high, 3) + "] p " + num(p->p_value, 3) + " |";
      }
      md << "| " << subj << " | " << sim::to_string(m) << " | " << pairs << " |" << row << "\n";
    }
  return md.str();
}

// The reductions table's header: a score column per method, a reduction column per method
// other than PTP (when PTP ran).
std::string reductions_header(const SimConfig& c, bool has_ptp) {
  std::ostringstream reductions;
  std::string rule = "| --- |";
  reductions << "\n| subject |";
  for (sim::Method m : c.methods) {
    reductions << " score " << method_label(m) << " |";
    rule += " --- |";
  }
  for (sim::Method m : c.methods)
    if (has_ptp && m != sim::Method::Ptp) {
      const std::string name =
          c.methods.size() > 2 ? std::string(" ") + method_label(m) + " reduction" : " reduction";
      reductions << name << " vs PTP (%) | 95 % CI (%) | Wilcoxon p |";
      rule += " --- | --- | --- |";
    }
  reductions << "\n" << rule << "\n";
  return reductions.str();
}

// summary.md (Table II-like: per subject and arm, mean +- sd over its trials, per method) and
// the reductions table printed on the console.
std::pair<std::string, std::string> summary_markdown(
    const SimConfig& c, const std::vector<sim::TrialSummary>& summaries) {
  std::ostringstream md;
  md << "# " << c.scenario << " (" << summaries.size() / c.methods.size() << " trials x "
     << c.methods.size() << " methods)\n\n"
     << "Mean +- sd over the trials. Every method is timed by one rule ("
     << sim::timing_text(c.base.design)
     << ") and scored over the same window: the onset, the motion "
     << "and the " << num(c.base.hold_time, 1)
     << " s hold at the target. Score: time average of the continuous RULA surrogate over the "
        "window, with the assessor inputs of the subject's field; reduction = (PTP - CSEF) / PTP "
        "of the mean scores. f_e > 0: % of the window outside Omega (where the field's gradient "
        "can act). RMSE: planned vs "
        "executed human joints (rad). Effort proxy: integral of the squared human joint "
        "torques.\n\n"
     << "| subject | method | score | RULA | f_e | f_e > 0 (%) | RMSE q1 | RMSE q2 | RMSE q3 | "
        "RMSE q4 | effort | peak force (N) | max tau (Nm) | max dtau/dt (Nm/s) |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::vector<std::string> order;
  for (const auto& s : summaries)
    if (std::find(order.begin(), order.end(), s.subject) == order.end()) order.push_back(s.subject);
  const bool has_ptp =
      std::find(c.methods.begin(), c.methods.end(), sim::Method::Ptp) != c.methods.end();
  std::ostringstream reductions;
  reductions << reductions_header(c, has_ptp);
  for (const std::string& subj : order) {
    std::map<sim::Method, MeasureStats> st = subject_stats(summaries, subj);
    for (sim::Method m : c.methods) {
      MeasureStats& x = st[m];
      md << "| " << subj << " | " << sim::to_string(m) << " | " << x["score"].pm() << " | "
         << x["rula"].pm() << " | " << x["f_e"].pm() << " | " << x["f_e > 0"].pm(1) << " | "
         << x["rmse0"].pm() << " | " << x["rmse1"].pm() << " | " << x["rmse2"].pm() << " | "
         << x["rmse3"].pm() << " | " << x["effort"].pm(1) << " | " << x["force"].pm(1) << " | "
         << x["tau"].pm(2) << " | " << x["rate"].pm(0) << " |\n";
    }
    reductions << "| " << subj << " |";
    for (sim::Method m : c.methods) reductions << " " << num(st[m]["score"].mean(), 3) << " |";
    const double b = st[sim::Method::Ptp]["score"].mean();
    for (sim::Method m : c.methods)
      if (has_ptp && m != sim::Method::Ptp)
        reductions << " " << num(b > 0 ? 100.0 * (b - st[m]["score"].mean()) / b : 0.0, 2) << " | "
                   << reduction_interval(summaries, subj, m, b) << " |";
    reductions << "\n";
  }
  double wall = 0, simulated = 0;
  for (const auto& s : summaries) wall += s.wall_time, simulated += s.sim_time;
  const std::vector<ActivationRow> rows = subject_method_rows(c, order, summaries);
  std::vector<std::string> names;
  for (const SimSubject& subject : c.subjects) names.push_back(subject.name);
  md << behaviour_table(c.population, c.base.plant.intent.swivel, names)
     << score_course_table("subject | method", rows) << activation_table("subject | method", rows);
  if (has_ptp) md << paired_markdown(c, order, summaries);
  md << reductions.str() << "\nSimulated " << num(simulated, 1) << " s in " << num(wall, 1)
     << " s of wall time (real-time factor " << num(wall > 0 ? simulated / wall : 0.0, 1) << ").\n";
  return {md.str(), reductions.str()};
}

}  // namespace
}  // namespace single_arm

Result<std::vector<sim::TrialSummary>> run_single_arm_trials(const SimConfig& c) {
  using namespace single_arm;
  Result<std::vector<SubjectSetup>> setups = setup_subjects(c);
  if (!setups) return make_error(setups.error());
  Campaign campaign;
  campaign.in_memory = true;
  std::ostringstream quiet;
  if (Result<void> r = run_trials(c, *setups, {}, campaign, quiet); !r)
    return make_error(r.error());
  return campaign.summaries;
}

Result<PairedComparison> score_against_ptp(const std::vector<sim::TrialSummary>& summaries,
                                           const std::string& subject, sim::Method m) {
  return single_arm::paired_against_ptp(summaries, subject, m, "score");
}

Result<void> run_single_arm_study(const SimConfig& c, const std::filesystem::path& dir,
                                  const SimulationOptions& options, std::ostream& out) {
  using namespace single_arm;
  Result<std::vector<SubjectSetup>> setups = setup_subjects(c);
  if (!setups) return make_error(setups.error());
  std::error_code ec;
  std::filesystem::create_directories(dir / "trials", ec);
  if (ec || !std::filesystem::is_directory(dir / "trials"))
    return make_error(dir.string() + ": cannot create the output folder");
  Campaign campaign;
  campaign.series
      << "trial,subject,method,time,surrogate,f_e,hand_x,hand_y,hand_z,time_after_onset\n";
  if (Result<void> r = run_trials(c, *setups, dir, campaign, out); !r) return r;
  const std::vector<sim::TrialSummary>& summaries = campaign.summaries;
  if (auto w = write_text_file((dir / "summary.csv").string(), summary_csv(summaries)); !w)
    return w;
  if (auto w = write_text_file((dir / "series.csv").string(), campaign.series.str()); !w) return w;
  const auto [md, reductions] = summary_markdown(c, summaries);
  if (auto w = write_text_file((dir / "summary.md").string(), md); !w) return w;
  out << reductions.substr(1) << "wrote " << (dir / "summary.md").string() << ", "
      << (dir / "summary.csv").string() << ", " << summaries.size() << " logs in "
      << (dir / "trials").string() << "\n";
  if (options.figures) return draw_sim_figures(dir, out);
  return {};
}

}  // namespace csef::study
