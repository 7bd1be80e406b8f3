// bake_tsef: determinism across thread counts, the stored layers against the solver, the
// runtime gradient of the baked value layer against the analytic TSEF gradient, the
// branch-switch flags, and one-line errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include "csef/baker/bake_tsef.hpp"
#include "csef/baker/bake_tsef_switches.hpp"
#include "csef/fields/tsef_presets.hpp"
#include "csef/runtime/any_grid.hpp"

using namespace csef;
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

baker::TsefBakeOptions quiet(int threads) {
  baker::TsefBakeOptions o;
  o.threads = threads;
  o.quiet = true;
  return o;
}

baker::GridSpec box(std::vector<double> lo, std::vector<double> hi, std::vector<int> n) {
  const int d = static_cast<int>(lo.size());
  fields::JointVector l(d), h(d);
  for (int i = 0; i < d; ++i) {
    l[i] = lo[static_cast<std::size_t>(i)];
    h[i] = hi[static_cast<std::size_t>(i)];
  }
  return baker::make_grid(l, h, n).value();
}

}  // namespace

TEST_CASE("bake tsef: 1 and 2 threads give bit-identical layers (both models)") {
  for (const auto& def :
       {fields::paper_upper_limb4_tsef(fields::Side::Left), fields::paper_planar2_tsef()}) {
    const double spacing = def.task_dim() == 3 ? 0.08 : 0.05;
    auto g = baker::tsef_grid(def, spacing);
    REQUIRE(g.ok());
    auto a = baker::bake_tsef(def, *g, quiet(1));
    auto b = baker::bake_tsef(def, *g, quiet(2));
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(a->stats.threads == 1);
    CHECK(b->stats.threads == 2);
    CHECK(same_bits(a->value, b->value));
    CHECK(same_bits(a->q_star, b->q_star));
    CHECK(same_bits(a->runner_up, b->runner_up));
    CHECK(same_bits(a->gradient, b->gradient));
    CHECK(same_bits(a->branch_count, b->branch_count));
    CHECK(same_bits(a->reachable, b->reachable));
    CHECK(same_bits(a->best_branch, b->best_branch));
    CHECK(a->stats.reachable_voxels == b->stats.reachable_voxels);
    CHECK(a->stats.branch_histogram == b->stats.branch_histogram);
    CHECK(a->stats.reachable_voxels > 0);
    CHECK(a->stats.max_fk_error < 1e-9);
  }
}

TEST_CASE("bake tsef: layers equal the solver, with the penalty and fill conventions") {
  const auto def = fields::paper_upper_limb4_tsef();
  auto g = baker::tsef_grid(def, 0.1);
  REQUIRE(g.ok());
  // Reach 0.6755 m: voxel centres (k + 1/2) 0.1 m from -0.75 to 0.75 (an OctoMap's cells).
  CHECK(g->axes[0].min == Approx(-0.75));
  CHECK(g->axes[0].count == 16);
  auto b = baker::bake_tsef(def, *g, quiet(2));
  REQUIRE(b.ok());
  const fields::TsefSolver solver(def);
  double p_raw[3];
  std::uint64_t reach = 0;
  std::array<std::uint64_t, baker::kBranchHistogramBins> hist{};
  for (std::uint64_t i = 0; i < g->node_count(); ++i) {
    g->node(i, p_raw);
    fields::TaskVector p(3);
    p << p_raw[0], p_raw[1], p_raw[2];
    const auto s = solver.solve(p);
    REQUIRE(b->value[i] == static_cast<float>(s.value));
    REQUIRE(b->reachable[i] == (s.reachable() ? 1 : 0));
    REQUIRE(b->branch_count[i] == s.branch_count);
    REQUIRE(b->runner_up[i] == static_cast<float>(s.runner_up));
    for (int k = 0; k < 4; ++k) REQUIRE(b->q_star[4 * i + k] == static_cast<float>(s.q_star[k]));
    for (int k = 0; k < 3; ++k)
      REQUIRE(b->gradient[3 * i + k] == static_cast<float>(s.gradient[k]));
    if (!s.reachable()) {
      REQUIRE(b->value[i] == 1000.0f);
      REQUIRE(b->runner_up[i] == 1000.0f);
      REQUIRE(b->best_branch[i] == 255);
      for (int k = 0; k < 4; ++k) REQUIRE(b->q_star[4 * i + k] == 0.0f);
      for (int k = 0; k < 3; ++k) REQUIRE(b->gradient[3 * i + k] == 0.0f);
    } else {
      REQUIRE(b->value[i] < 100.0f);
      if (s.branch_count < 2) REQUIRE(b->runner_up[i] == 1000.0f);
      ++reach;
    }
    ++hist[static_cast<std::size_t>(std::min(s.branch_count, 7))];
  }
  CHECK(b->stats.reachable_voxels == reach);
  CHECK(b->stats.branch_histogram == hist);
  CHECK(b->stats.voxels == g->node_count());
}

TEST_CASE("bake tsef: the runtime gradient of the value layer matches the analytic gradient") {
  // A 2 cm sub-box in front of the right shoulder; checked at cell centres whose eight
  // corners are reachable and not branch switches, away from the F_e = 0 apex.
  const auto def = fields::paper_upper_limb4_tsef();
  const auto g = box({0.05, -0.45, -0.45}, {0.45, 0.15, 0.05}, {21, 31, 26});
  auto b = baker::bake_tsef(def, g, quiet(2));
  REQUIRE(b.ok());
  const auto flags = baker::flag_branch_switches(*b);
  auto any = runtime::AnyGrid::create(g.axes, b->value);
  REQUIRE(any.ok());
  const fields::TsefSolver solver(def);
  std::mt19937_64 rng(41);
  const int nx = g.axes[0].count, ny = g.axes[1].count, nz = g.axes[2].count;
  auto at = [&](int x, int y, int z) { return (static_cast<std::uint64_t>(x) * ny + y) * nz + z; };
  int checked = 0, tried = 0;
  double worst = 0.0;
  while (checked < 150 && tried < 20000) {
    ++tried;
    const int x = std::uniform_int_distribution<int>(0, nx - 2)(rng);
    const int y = std::uniform_int_distribution<int>(0, ny - 2)(rng);
    const int z = std::uniform_int_distribution<int>(0, nz - 2)(rng);
    bool ok = true;
    for (int c = 0; c < 8 && ok; ++c) {
      const auto i = at(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1));
      ok = b->reachable[i] && !flags[i] && b->value[i] > 0.2f;
    }
    if (!ok) continue;
    double q[3];
    for (int a = 0; a < 3; ++a) {
      const int idx = a == 0 ? x : (a == 1 ? y : z);
      q[a] = g.axes[static_cast<std::size_t>(a)].node(idx) +
             0.5 * g.axes[static_cast<std::size_t>(a)].spacing();
    }
    fields::TaskVector p(3);
    p << q[0], q[1], q[2];
    const auto s = solver.solve(p);
    // Away from the reachable boundary: the centre's neighbourhood stays reachable.
    if (!s.reachable() || s.runner_up - s.value < 0.1) continue;
    double v = 0.0, grad[3];
    REQUIRE(any->sample(q, &v, grad) == runtime::Status::Ok);
    const Eigen::Vector3d gr(grad[0], grad[1], grad[2]);
    const Eigen::Vector3d ga(s.gradient[0], s.gradient[1], s.gradient[2]);
    // The n-linear gradient at a cell centre is a central difference over the cell:
    // second-order accurate, so a few per cent at 2 cm.
    const double err = (gr - ga).norm() / std::max(ga.norm(), 1.0);
    worst = std::max(worst, err);
    CHECK(err < 0.1);
    ++checked;
  }
  INFO("worst relative gradient error " << worst);
  CHECK(checked >= 100);
}

TEST_CASE("bake tsef: branch switches are flagged where the best branch changes") {
  const auto def = fields::paper_planar2_tsef();
  auto g = baker::tsef_grid(def, 0.04);
  REQUIRE(g.ok());
  auto b = baker::bake_tsef(def, *g, quiet(2));
  REQUIRE(b.ok());
  const auto flags = baker::flag_branch_switches(*b);
  REQUIRE(flags.size() == b->value.size());
  const int nx = g->axes[0].count, ny = g->axes[1].count;
  std::uint64_t flagged = 0, switches = 0;
  for (int x = 0; x < nx; ++x) {
    for (int y = 0; y < ny; ++y) {
      const auto i = static_cast<std::uint64_t>(x) * ny + y;
      flagged += flags[i];
      if (!b->reachable[i]) {
        CHECK(flags[i] == 0);
        continue;
      }
      if (b->runner_up[i] - b->value[i] < 0.05f) CHECK(flags[i] == 1);
      if (y + 1 < ny && b->reachable[i + 1] && b->best_branch[i] != b->best_branch[i + 1]) {
        ++switches;
        CHECK(flags[i] == 1);
        CHECK(flags[i + 1] == 1);
      }
    }
  }
  CHECK(switches > 0);
  CHECK(flagged > 0);
  CHECK(flagged < b->stats.reachable_voxels / 2);
}

TEST_CASE("bake tsef: bad input is refused in one line") {
  const auto def = fields::paper_upper_limb4_tsef();
  const auto g2 = box({-1, -1}, {1, 1}, {5, 5});
  auto r = baker::bake_tsef(def, g2, quiet(1));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().find("grid: 2 axes") == 0);
  auto small = baker::tsef_grid(def, 0.01);
  REQUIRE(small.ok());
  baker::TsefBakeOptions o = quiet(1);
  o.max_memory = 1 << 20;
  r = baker::bake_tsef(def, *small, o);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().find("max_memory allows 1.0 MiB") != std::string::npos);
  auto bad = def;
  bad.penalty = 0.5;
  r = baker::bake_tsef(bad, *small, quiet(1));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().find("penalty") == 0);
  CHECK_FALSE(baker::tsef_grid(def, 0.0).ok());
  CHECK_FALSE(baker::tsef_grid(def, -1.0).ok());
  for (const auto& e : {r.error(), baker::tsef_grid(def, 0.0).error()})
    CHECK(e.find('\n') == std::string::npos);
}
