// The task-space field through the CLI: bake (HDF5 and the two OctoMap trees), inspect,
// query and verify, for the paper's 2-DoF arm and a coarse 4-DoF upper limb.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "cli_harness.hpp"
#include "csef/config/bake_config.hpp"
#include "csef/study/experiment_config.hpp"
#ifdef CSEF_HAVE_SIM
#include "csef/study/cocarrying_config.hpp"
#include "csef/study/sim_config.hpp"
#endif
#include "csef/formats/hdf5_io.hpp"
#include "csef/formats/octomap_io.hpp"
#include "csef/metadata/field_summary.hpp"

using namespace csef;
using csef::test::csef_run;
using csef::test::light_config;
using csef::test::line_count;
using csef::test::scratch_dir;
using csef::test::source_path;
using csef::test::write_text;

TEST_CASE("tsef 2-DoF: the shipped config bakes, inspects, queries and verifies") {
  const auto dir = scratch_dir("tsef-2dof");
  const std::string out = (dir / "t.h5").string();
  auto bake = csef_run({"bake", source_path("configs/paper_2dof_tsef.ini"), "--out", out, "-q"});
  INFO(bake.err);
  REQUIRE(bake.code == 0);
  CHECK(!std::filesystem::exists(dir / "t.ot"));  // OctoMap is 3-D only
  auto f = formats::read_field(out);
  REQUIRE(f.ok());
  CHECK(f->kind == "tsef");
  // The reachable area is the annulus 0.2 m < |p| < 1.8 m: pi (1.8^2 - 0.2^2) = 10.05 m^2.
  const auto* reach = f->find_layer("reachable");
  REQUIRE(reach != nullptr);
  double n = 0;
  for (float r : reach->data) n += r;
  CHECK(n * 0.02 * 0.02 == Approx(std::numbers::pi * (1.8 * 1.8 - 0.2 * 0.2)).epsilon(0.01));
  // The summary `inspect` prints: over the reachable voxels only, against a direct count.
  const metadata::FieldSummary sum = metadata::summarise(f.value());
  double total = 0.0, top = 0.0;
  for (std::size_t i = 0; i < reach->data.size(); ++i)
    if (reach->data[i] != 0.0f) {
      total += f->value.data[i];
      top = std::max(top, static_cast<double>(f->value.data[i]));
    }
  CHECK(sum.is_tsef);
  CHECK(sum.reachable == static_cast<std::uint64_t>(n));
  CHECK(sum.values.count == sum.reachable);
  CHECK(sum.values.mean == Approx(total / n).epsilon(1e-12));
  CHECK(sum.values.max == top);
  CHECK(sum.values.max < 1000.0);  // the penalty is not a value
  std::uint64_t per_branch = 0;
  for (const auto& [count, voxels] : sum.branches) {
    CHECK(count >= 1);
    per_branch += voxels;
  }
  CHECK(per_branch == sum.reachable);
  auto inspect = csef_run({"inspect", out});
  REQUIRE(inspect.code == 0);
  CHECK(inspect.out.find("reachable ") != std::string::npos);
  CHECK(inspect.out.find("branches  0: ") == std::string::npos);  // only reachable voxels
  CHECK(inspect.out.find("over the reachable voxels") != std::string::npos);
  CHECK(inspect.out.find("2: ") != std::string::npos);
  CHECK(inspect.out.find("switches  ") != std::string::npos);
  // A point on the positive x axis at 1 m: reachable, value matches a sample; far away: penalty.
  auto q = csef_run({"query", out}, "1.0,0.3\n5,5\n");
  REQUIRE(q.code == 0);
  CHECK(q.out.find(",ok\n") != std::string::npos);
  CHECK(q.out.find("1000,0,0,out_of_bounds") != std::string::npos);
  // --samples is the number of voxels checked, above the default 60 too.
  auto verify = csef_run({"verify", out, "--samples", "100"});
  INFO(verify.out << verify.err);
  CHECK(verify.code == 0);
  CHECK(verify.out.find(" 100 random reachable voxels") != std::string::npos);
}

TEST_CASE("tsef 4-DoF: HDF5 and OctoMap outputs agree, verify passes, both arms") {
  const auto dir = scratch_dir("tsef-4dof");
  const std::string cfg = write_text(dir / "c.ini",
      "[field]\nkind = tsef\nmodel = upper_limb4\n[subject]\narm = both\n[task]\npreset = paper\n"
      "[grid]\nspacing = 0.06\n");
  const std::string out = (dir / "t.h5").string();
  auto bake = csef_run({"bake", cfg, "--out", out, "-q"});
  INFO(bake.err);
  REQUIRE(bake.code == 0);
  CHECK(line_count(bake.out) == 2);
  for (const std::string arm : {"right", "left"}) {
    const std::string h5 = (dir / ("t_" + arm + ".h5")).string();
    const std::string ot = (dir / ("t_" + arm + ".ot")).string();
    REQUIRE(std::filesystem::exists(dir / ("t_" + arm + ".color.ot")));
    auto f = formats::read_field(h5);
    REQUIRE(f.ok());
    auto tree = formats::read_ergo_octree(ot, 1000.0f);
    INFO(tree.error());
    REQUIRE(tree.ok());
    // Every reachable voxel of the HDF5 file is in the tree with its value (to the quantum).
    const auto* reach = f->find_layer("reachable");
    const auto* tree_reach = tree->find_layer("reachable");
    REQUIRE(tree_reach != nullptr);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < reach->data.size(); ++i) {
      if (reach->data[i] == 0.0f) continue;
      double p[3];
      std::size_t rest = i;
      for (int a = 2; a >= 0; --a) {
        const auto c = static_cast<std::size_t>(f->axes[a].axis.count);
        p[a] = f->axes[a].axis.node(static_cast<int>(rest % c));
        rest /= c;
      }
      std::size_t j = 0;
      for (int a = 0; a < 3; ++a) {
        const auto& ax = tree->axes[a].axis;
        j = j * static_cast<std::size_t>(ax.count) +
            static_cast<std::size_t>(std::lround((p[a] - ax.min) / ax.spacing()));
      }
      REQUIRE(tree_reach->data[j] == 1.0f);
      REQUIRE(std::abs(tree->value.data[j] - f->value.data[i]) <= 0.5e-3 + 1e-6);
      ++checked;
    }
    CHECK(checked > 100);
    auto verify = csef_run({"verify", h5, "--samples", "20"});
    INFO(verify.out << verify.err);
    CHECK(verify.code == 0);
  }
  // The left arm is the mirror image: value(x, y, z) of the left = value(x, -y, z) of the right.
  auto r = formats::read_field((dir / "t_right.h5").string());
  auto l = formats::read_field((dir / "t_left.h5").string());
  const int nx = r->axes[0].axis.count, ny = r->axes[1].axis.count, nz = r->axes[2].axis.count;
  REQUIRE(r->axes[1].axis.min == Approx(-r->axes[1].axis.max));
  for (int x = 0; x < nx; x += 3)
    for (int y = 0; y < ny; ++y)
      for (int z = 0; z < nz; z += 3)
        REQUIRE(l->value.data[(x * ny + y) * nz + z] ==
                Approx(r->value.data[(x * ny + (ny - 1 - y)) * nz + z]).margin(1e-4));
}

TEST_CASE("tsef configs: bad keys name the file, key and value") {
  const auto dir = scratch_dir("tsef-config");
  auto error_of = [&](const std::string& text) {
    const std::string path = write_text(dir / "c.ini", text);
    auto c = config::load_bake_config(path);
    REQUIRE(!c.ok());
    return c.error().substr(path.size() + 2);
  };
  const std::string base = "[field]\nkind = tsef\nmodel = upper_limb4\n[task]\npreset = paper\n";
  CHECK(error_of(base + "[grid]\npoints = 10\n") == "grid.points = '10': a tsef grid is set by grid.spacing (m)");
  CHECK(error_of(base + "[grid]\nspacing = -1\n") == "grid.spacing = '-1': must be in [0.0001, 1] m");
  CHECK(error_of(base + "[task]\np0 = 0, 0\n") == "task.p0 = '0, 0': 2 coordinates, the task space of upper_limb4 has 3");
  CHECK(error_of("[field]\nkind = tsef\nmodel = planar2\n[task]\npreset = paper\n[output]\noctomap = true\n") ==
        "output.octomap = 'true': OctoMap trees are 3-D only");
  CHECK(error_of("[field]\nkind = csef\nmodel = planar2\n[task]\npreset = paper\n[grid]\nspacing = 0.1\n") ==
        "grid.spacing = '0.1': only used with field.kind = tsef");
  CHECK(error_of("[field]\nkind = vsef\nmodel = planar2\n") ==
        "field.kind = 'vsef': unknown field kind (expected csef or tsef)");
  CHECK(error_of(base + "[task]\nregion = assessor\ntau = 2.5\n").find("task.region = ") == 0);
}

TEST_CASE("tsef 4-DoF: the shipped 1 cm config bakes and verifies") {
  const auto dir = scratch_dir("tsef-4dof-default");
  const std::string out = (dir / "t.h5").string();
  // Under sanitizers 2 cm voxels, 8x fewer (docs/benchmarks.md, "CI time").
  const std::string config =
      light_config("configs/upper_limb_4dof_tsef.ini", dir, "spacing", "0.02");
  auto bake = csef_run({"bake", config, "--out", out, "-q"});
  INFO(bake.err);
  REQUIRE(bake.code == 0);
  CHECK(std::filesystem::exists(dir / "t.ot"));
  CHECK(std::filesystem::exists(dir / "t.color.ot"));
  auto verify = csef_run({"verify", out, "--samples", "20"});
  INFO(verify.out << verify.err);
  CHECK(verify.code == 0);
}

TEST_CASE("every config in configs/ loads") {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("configs"))) {
    if (entry.path().extension() != ".ini") continue;
    // A bake config, an experiment config (csef plan/experiment) naming two bake configs, or
    // a simulation config (csef simulate).
    auto c = config::load_bake_config(entry.path().string());
    auto e = study::load_experiment_config(entry.path().string());
    bool loads = c.ok() || e.ok();
    std::string why = c.error() + " / " + e.error();
    if (entry.path().filename().string().rfind("sim_", 0) == 0) {
#ifdef CSEF_HAVE_SIM
      auto s = study::load_sim_config(entry.path().string());
      auto co = study::load_cocarrying_config(entry.path().string());
      loads = loads || s.ok() || co.ok();
      why += " / " + s.error() + " / " + co.error();
#else
      continue;  // csef simulate is not built
#endif
    }
    INFO(entry.path() << ": " << why);
    CHECK(loads);
    ++n;
  }
  CHECK(n >= 13);
}
