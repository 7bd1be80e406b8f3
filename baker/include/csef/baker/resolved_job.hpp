// ResolvedJob: a BakeJob checked and resolved once, for every later stage (the memory plan,
// the bake, the file images, the write) to take as it is: the field kind and the region as
// enums, and per arm the model built from the subject (with the subject's joint limits), the
// definition actually baked (q_opt from the assessor when asked) and the grid. Nothing after
// resolve_job builds a model, runs the assessor's optimum or parses a kind again.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "csef/baker/bake_job.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/fields/csef.hpp"
#include "csef/fields/model_registry.hpp"
#include "csef/fields/region.hpp"
#include "csef/fields/side.hpp"
#include "csef/fields/tsef.hpp"
#include "csef/runtime/result.hpp"

namespace csef::baker {

/// What a job bakes.
enum class FieldKind {
  Csef,  ///< "csef": the joint-space field on a grid over the joint limits
  Tsef,  ///< "tsef": the task-space field on tsef_grid(definition, spacing)
};

/// "csef" or "tsef" (the names of configs, BakeJob::kind and files).
std::string_view to_string(FieldKind kind) noexcept;
/// The kind named `name` (as to_string), or nullopt.
std::optional<FieldKind> field_kind_from_string(std::string_view name) noexcept;

/// One arm of a resolved job.
struct ResolvedArm {
  fields::Side side = fields::Side::Right;
  fields::ArmModel model;       ///< built once from the subject for this side, its limits applied
  fields::CsefDefinition csef;  ///< the joint-space definition baked (q_opt from the assessor
                                ///< when asked; for kind tsef, the TSEF's inner field)
  std::optional<fields::TsefDefinition> tsef;  ///< kind tsef: the arm's TSEF definition
  GridSpec grid;  ///< kind csef: the joint limits at BakeJob::points nodes (rad); kind tsef:
                  ///< tsef_grid(*tsef, BakeJob::spacing) (m)
};

struct ResolvedJob {
  /// The job as given: what the files record (path, text, subject, task, targets, the
  /// assessor's settings, the outputs).
  BakeJob definition;
  FieldKind kind = FieldKind::Csef;
  /// The region's kind (RegionKind::LevelSet: the assessor's level set).
  fields::RegionKind region = fields::RegionKind::Point;
  std::vector<ResolvedArm> arms;  ///< one per BakeJob::arms entry, in order

  /// The region is the assessor's level set.
  bool region_from_assessor() const noexcept { return region == fields::RegionKind::LevelSet; }
};

/// Resolves every arm of `job`: builds its model, and (kind csef) the grid over its joint
/// limits, with the assessor's optimum as q_opt where asked; (kind tsef) its TSEF definition
/// and grid. Errors are one line, prefixed with job.path (the bake's own messages: an unknown
/// kind or model, bad limits or grid, an assessor without a RULA model, an optimum that
/// fails). Not real-time safe (builds models, allocates).
Result<ResolvedJob> resolve_job(const BakeJob& job);

}  // namespace csef::baker
