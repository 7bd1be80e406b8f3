#include "csef/fields/model_registry.hpp"

#include <array>

#include "csef/fields/presets.hpp"

namespace csef::fields {
namespace {

template <KinematicModel M>
constexpr ModelEntry entry_of(int default_grid_points, double default_task_spacing, bool rula,
                              CsefDefinition (*paper_csef)()) {
  ModelEntry e;
  e.name = M::kName;
  e.dof = M::kDof;
  e.task_dim = M::kTaskDim;
  e.has_sides = M::kHasSides;
  e.sized_by_subject = M::kSizedBySubject;
  e.rula = rula;
  e.default_grid_points = default_grid_points;
  e.default_task_spacing = default_task_spacing;
  e.paper_csef = paper_csef;
  e.from_subject = [](const Subject& s) -> Result<ArmModel> {
    Result<M> m = M::from_subject(s);
    if (!m) return make_error(m.error());
    return ArmModel(std::move(m.value()));
  };
  e.from_parameters = [](const ModelParameters& p, const JointVector& lo,
                         const JointVector& hi) -> Result<ArmModel> {
    Result<M> m = M::from_parameters(p, lo, hi);
    if (!m) return make_error(m.error());
    return ArmModel(std::move(m.value()));
  };
  return e;
}

// The registry: one line per model, in the order of std::variant ArmModel. Grid defaults:
// 181 nodes per axis over [-pi, pi] is 2 degrees; 33 per axis keeps a 4-D grid at 1.2 M
// nodes; task-space voxels of 2 cm (planar, 1.8 m reach) and 1 cm (arm, 0.6 m reach).
const std::array<ModelEntry, std::variant_size_v<ArmModel>> kModels = {
    entry_of<PlanarArm2>(181, 0.02, false, &paper_planar2_csef),
    entry_of<UpperLimb4>(33, 0.01, true, &paper_upper_limb4_csef),
};

}  // namespace

std::span<const ModelEntry> registered_models() noexcept { return kModels; }

const ModelEntry* find_model(std::string_view name) noexcept {
  for (const ModelEntry& e : kModels)
    if (e.name == name) return &e;
  return nullptr;
}

const ModelEntry& model_entry(const ArmModel& model) noexcept { return kModels[model.index()]; }

std::string model_names(bool (*filter)(const ModelEntry&)) {
  std::string names;
  std::size_t n = 0;
  for (const ModelEntry& e : kModels) n += !filter || filter(e);
  std::size_t k = 0;
  for (const ModelEntry& e : kModels) {
    if (filter && !filter(e)) continue;
    if (k > 0) names += k + 1 == n ? " or " : ", ";
    names += e.name;
    ++k;
  }
  return names;
}

const ModelInfo& info(const ArmModel& model) noexcept {
  return std::visit([](const auto& m) -> const ModelInfo& { return m.info(); }, model);
}

Side side(const ArmModel& model) noexcept {
  return std::visit([](const auto& m) { return m.side(); }, model);
}

double reach(const ArmModel& model) noexcept {
  return std::visit([](const auto& m) { return m.reach(); }, model);
}

Result<void> validate(const ArmModel& model) {
  return std::visit([](const auto& m) { return m.validate(); }, model);
}

ModelParameters parameters(const ArmModel& model) {
  return std::visit([](const auto& m) { return m.parameters(); }, model);
}

TaskVector fk(const ArmModel& model, const JointVector& q) noexcept {
  return std::visit(
      [&](const auto& m) -> TaskVector {
        using M = std::decay_t<decltype(m)>;
        return m.fk(q.template head<M::kDof>());
      },
      model);
}

TaskJacobian jacobian(const ArmModel& model, const JointVector& q) noexcept {
  return std::visit(
      [&](const auto& m) -> TaskJacobian {
        using M = std::decay_t<decltype(m)>;
        return m.jacobian(q.template head<M::kDof>());
      },
      model);
}

}  // namespace csef::fields
