#include "csef/baker/bake_tsef_switches.hpp"

#include <cmath>

namespace csef::baker {

std::vector<std::uint8_t> flag_branch_switches(const TsefBake& bake,
                                               const BranchSwitchOptions& options) {
  const std::uint64_t n = bake.grid.node_count();
  std::vector<std::uint8_t> flag(n, 0);
  if (bake.value.size() != n) return flag;
  const int d = bake.grid.dim();
  const auto dof = static_cast<std::uint64_t>(bake.dof);
  // Strides of the row-major layout (axis 0 slowest).
  std::vector<std::uint64_t> stride(static_cast<std::size_t>(d), 1);
  for (int a = d - 2; a >= 0; --a)
    stride[static_cast<std::size_t>(a)] =
        stride[static_cast<std::size_t>(a + 1)] *
        static_cast<std::uint64_t>(bake.grid.axes[static_cast<std::size_t>(a + 1)].count);
  auto differs = [&](std::uint64_t i, std::uint64_t j) {
    if (bake.best_branch[i] != bake.best_branch[j]) return true;
    for (std::uint64_t k = 0; k < dof; ++k)
      if (std::abs(bake.q_star[i * dof + k] - bake.q_star[j * dof + k]) > options.q_jump)
        return true;
    return false;
  };
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!bake.reachable[i]) continue;
    if (static_cast<double>(bake.runner_up[i]) - static_cast<double>(bake.value[i]) <
        options.value_margin) {
      flag[i] = 1;
      continue;
    }
    for (int a = 0; a < d && !flag[i]; ++a) {
      const auto s = stride[static_cast<std::size_t>(a)];
      const auto c = static_cast<std::uint64_t>(bake.grid.axes[static_cast<std::size_t>(a)].count);
      const std::uint64_t coord = (i / s) % c;
      if (coord > 0 && bake.reachable[i - s] && differs(i, i - s)) flag[i] = 1;
      if (coord + 1 < c && bake.reachable[i + s] && differs(i, i + s)) flag[i] = 1;
    }
  }
  return flag;
}

}  // namespace csef::baker
