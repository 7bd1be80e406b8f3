#include "csef/study/plan_session.hpp"

#include <array>
#include <cmath>
#include <variant>

#include "csef/baker/bake_job.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/fields/tsef.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/job_files.hpp"
#include "csef/planner/arm.hpp"
#include "csef/planner/case2.hpp"
#include "csef/planner/ptp_planner.hpp"
#include "csef/planner/tsef_planner.hpp"

namespace csef::study {

Result<planner::Method> parse_planner(std::string_view text) {
  for (planner::Method k : kAllPlanners)
    if (text == planner::to_string(k)) return k;
  return make_error("unknown planner '" + std::string(text) + "' (expected csef, tsef or ptp)");
}

Result<planner::TsefGraph> tsef_graph(const formats::FieldFile& f) {
  const formats::Layer* reach = f.find_layer(metadata::kLayerReachable);
  const formats::Layer* q = f.find_layer(metadata::kLayerQStar);
  if (f.kind != "tsef" || !reach || !q)
    return make_error("not a TSEF file (kind tsef with layers value, reachable, q_star)");
  std::vector<runtime::Axis> axes;
  for (const formats::AxisInfo& a : f.axes) axes.push_back(a.axis);
  return planner::make_tsef_graph(std::move(axes), f.value.data, reach->data, q->data,
                                  q->components);
}

// Everything model-specific, held by the model's type (a KinematicModel).
template <class Model>
struct Typed {
  static constexpr int kDof = Model::kDof;
  static constexpr int kTask = Model::kTaskDim;
  Model arm;
  planner::BakedQStar<kTask> q_star;
};

// A Typed<M> for each registered model M, in the registry's order (no list of models here).
template <class Variant>
struct TypedOf;
template <class... Models>
struct TypedOf<std::variant<Models...>> {
  using type = std::variant<Typed<Models>...>;
};

struct PlanSession::State {
  ExperimentConfig config;
  formats::FieldFile csef_file, tsef_file;
  runtime::AnyGrid csef;
  planner::TsefGraph graph;
  planner::AstarSearch search;
  fields::TsefDefinition definition;
  std::unique_ptr<fields::TsefSolver> ik;
  TypedOf<fields::ArmModel>::type typed;
};

PlanSession::PlanSession(std::unique_ptr<State> state) : s_(std::move(state)) {}
PlanSession::~PlanSession() = default;

Result<std::unique_ptr<PlanSession>> PlanSession::create(const ExperimentConfig& config,
                                                         bool quiet) {
  if (config.csef.region_from_assessor())
    return make_error(config.csef.path +
                      ": task.region = assessor: the planners' metrics need an analytic region "
                      "(point, ball or box)");
  auto s = std::make_unique<State>();
  s->config = config;
  baker::BakeOptions bo;
  bo.quiet = quiet;
  Result<std::vector<metadata::BakeProduct>> c = metadata::csef_job_files(config.csef, "", bo);
  if (!c) return make_error(c.error());
  s->csef_file = std::move(c->front().file);
  baker::TsefBakeOptions to;
  to.quiet = quiet;
  Result<std::vector<metadata::TsefProduct>> t = metadata::tsef_job_files(config.tsef, "", to);
  if (!t) return make_error(t.error());
  s->tsef_file = std::move(t->front().file);
  Result<runtime::AnyGrid> grid = formats::to_runtime_grid(s->csef_file);
  if (!grid) return make_error(config.csef.path + ": " + grid.error());
  s->csef = std::move(grid.value());
  Result<planner::TsefGraph> g = tsef_graph(s->tsef_file);
  if (!g) return make_error(config.tsef.path + ": " + g.error());
  s->graph = std::move(g.value());
  Result<fields::TsefDefinition> def =
      baker::tsef_definition(config.tsef, config.tsef.arms.front());
  if (!def) return make_error(def.error());
  s->definition = def.value();
  s->ik = std::make_unique<fields::TsefSolver>(s->definition);
  if (!s->ik->ok()) return make_error(config.tsef.path + ": " + s->ik->error());

  Result<void> built = fields::with_model(
      s->definition.model, [&](const auto& arm) -> Result<void> {
        using M = std::decay_t<decltype(arm)>;
        using T = Typed<M>;
        std::array<runtime::Axis, T::kTask> axes;
        for (int i = 0; i < T::kTask; ++i) axes[i] = s->graph.axes[i];
        auto q = planner::make_baked_q_star(axes, s->graph.value, s->graph.q_star, s->graph.dof,
                                            s->definition.penalty);
        if (!q) return make_error(config.tsef.path + ": " + q.error());
        if (!s->csef.template as<T::kDof>())
          return make_error(config.csef.path + ": the CSEF grid is not " + std::to_string(T::kDof) +
                            "-D");
        s->typed = T{arm, std::move(q.value())};
        return {};
      });
  if (!built) return make_error(built.error());
  return std::unique_ptr<PlanSession>(new PlanSession(std::move(s)));
}

int PlanSession::dof() const noexcept { return s_->definition.dof(); }
int PlanSession::task_dim() const noexcept { return s_->definition.task_dim(); }
const formats::FieldFile& PlanSession::csef_file() const noexcept { return s_->csef_file; }
const formats::FieldFile& PlanSession::tsef_file() const noexcept { return s_->tsef_file; }

double PlanSession::analytic_f_e(const fields::JointVector& q) const {
  return fields::evaluate(s_->config.csef.csef, q).value;
}

fields::TaskVector PlanSession::hand(const fields::JointVector& q) const noexcept {
  return std::visit(
      [&](const auto& t) -> fields::TaskVector {
        using T = std::decay_t<decltype(t)>;
        const Eigen::Matrix<double, T::kTask, 1> p =
            s_->definition.p0.template head<T::kTask>() + t.arm.fk(q.template head<T::kDof>());
        return planner::to_task_vector(p);
      },
      s_->typed);
}

void PlanSession::random_case(std::mt19937_64& rng, fields::JointVector& start,
                              fields::TaskVector& target) const {
  const fields::ModelInfo& m = s_->definition.info();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto draw = [&] {
    fields::JointVector q(m.dof);
    for (int j = 0; j < m.dof; ++j) q[j] = m.lower[j] + (m.upper[j] - m.lower[j]) * u(rng);
    return q;
  };
  start = draw();
  target = hand(draw());
}

PlannedCase PlanSession::run(planner::Method kind, const fields::JointVector& start,
                             const fields::TaskVector& target, int repeats) {
  PlannedCase out;
  std::visit(
      [&](const auto& t) {
        using T = std::decay_t<decltype(t)>;
        constexpr int D = T::kDof, P = T::kTask;
        const runtime::Grid<D>& grid = *s_->csef.template as<D>();
        const Eigen::Matrix<double, P, 1> p0 = s_->definition.p0.template head<P>();
        // Wrong sizes become NaN inputs, which every planner answers with InvalidInput.
        Eigen::Matrix<double, D, 1> q0 = Eigen::Matrix<double, D, 1>::Constant(NAN);
        Eigen::Matrix<double, P, 1> p = Eigen::Matrix<double, P, 1>::Constant(NAN);
        if (start.size() == D) q0 = start;
        if (target.size() == P) p = target;
        auto once = [&] {
          switch (kind) {
            case planner::Method::Csef:
              return planner::plan_case2(grid, *s_->ik, planner::to_joint_vector(q0),
                                         planner::to_task_vector(p), s_->config.case2, &t.q_star);
            case planner::Method::Tsef:
              return planner::plan_tsef(s_->graph, s_->search, t.arm, p0, q0, p,
                                        s_->config.tsef_planner);
            case planner::Method::Ptp:
              break;
            case planner::Method::CsefOnline: {
              planner::Plan refused;
              refused.status = planner::PlanStatus::InvalidInput;
              refused.message = "csef_online is a closed-loop method, not a Table I planner";
              return refused;
            }
          }
          return planner::plan_ptp(grid, t.arm, p0, q0, p, s_->config.ptp);
        };
        out.time_s = planner::median_time(repeats, [&] { out.plan = once(); });
        out.metrics =
            planner::evaluate_path(out.plan, s_->config.csef.csef, t.arm, s_->definition.p0,
                                   planner::to_task_vector(p), s_->config.tolerances);
      },
      s_->typed);
  return out;
}

}  // namespace csef::study
