#include "csef/planner/tsef_graph.hpp"

#include <algorithm>
#include <cmath>

namespace csef::planner {

std::size_t TsefGraph::voxel_count() const noexcept {
  if (axes.empty()) return 0;
  std::size_t n = 1;
  for (const runtime::Axis& a : axes) n *= static_cast<std::size_t>(std::max(a.count, 0));
  return n;
}

fields::TaskVector TsefGraph::point(std::size_t i) const noexcept {
  fields::TaskVector p(dim());
  for (int d = dim() - 1; d >= 0; --d) {
    const auto c = static_cast<std::size_t>(axes[d].count);
    p[d] = axes[d].node(static_cast<int>(i % c));
    i /= c;
  }
  return p;
}

fields::JointVector TsefGraph::q(std::size_t i) const noexcept {
  fields::JointVector v(dof);
  for (int j = 0; j < dof; ++j) v[j] = q_star[i * static_cast<std::size_t>(dof) + j];
  return v;
}

std::size_t TsefGraph::nearest(const fields::TaskVector& p) const noexcept {
  std::size_t i = 0;
  for (int d = 0; d < dim(); ++d) {
    const runtime::Axis& a = axes[d];
    const double k = std::round((p[d] - a.min) / a.spacing());
    i = i * static_cast<std::size_t>(a.count) +
        static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(a.count - 1)));
  }
  return i;
}

Result<void> validate(const TsefGraph& g) {
  if (g.dim() != 2 && g.dim() != 3)
    return make_error("TSEF graph: " + std::to_string(g.dim()) + " axes, need 2 or 3");
  for (int d = 0; d < g.dim(); ++d)
    if (!g.axes[d].valid())
      return make_error("TSEF graph: axis " + std::to_string(d + 1) + " is invalid");
  if (g.dof < 1 || g.dof > fields::kMaxDof)
    return make_error("TSEF graph: dof " + std::to_string(g.dof) + ", need 1..7");
  const std::size_t n = g.voxel_count();
  if (g.value.size() != n || g.reachable.size() != n ||
      g.q_star.size() != n * static_cast<std::size_t>(g.dof))
    return make_error("TSEF graph: layer sizes do not match " + std::to_string(n) + " voxels");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(g.value[i]))
      return make_error("TSEF graph: F_e of voxel " + std::to_string(i) + " is not finite");
  for (const float v : g.q_star)
    if (!std::isfinite(v)) return make_error("TSEF graph: q_star has a non-finite entry");
  return {};
}

Result<TsefGraph> make_tsef_graph(std::vector<runtime::Axis> axes, std::vector<float> value,
                                  const std::vector<float>& reachable, std::vector<float> q_star,
                                  int dof) {
  TsefGraph g;
  g.axes = std::move(axes);
  g.dof = dof;
  g.value = std::move(value);
  g.q_star = std::move(q_star);
  g.reachable.reserve(reachable.size());
  for (float v : reachable) g.reachable.push_back(v != 0.0f ? 1 : 0);
  if (Result<void> valid = validate(g); !valid) return make_error(valid.error());
  return g;
}

}  // namespace csef::planner
