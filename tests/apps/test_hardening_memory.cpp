// --max-memory bounds the peak resident size of the whole bake, not an estimate of its arrays:
// csef bakes (analytic region, assessor region on both arms) and a TSEF bake with its trees
// run as child processes of the csef tool under a limit just above their planned peak, and
// the kernel's count of their peak (ru_maxrss of the child) must stay under the limit; a
// limit below the plan is refused before anything is written (docs/hardening.md, "Memory").
// A resource bound, not a timing. Skipped under the sanitizers (their shadow memory is not
// the tool's).
#include <sys/wait.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_harness.hpp"
#include "hardening_test_util.hpp"

namespace {

namespace fs = std::filesystem;

// The planned peak in MiB, read from the refusal under a 1 KiB limit ("needs up to X MiB").
double memory_planned_mib(const std::string& config, const fs::path& dir) {
  const std::string log = (dir / "plan.log").string();
  const csef::test::HardeningChild c = csef::test::hardening_run_child(
      {"bake", config, "--out", (dir / "plan.h5").string(), "-q", "--max-memory", "1K"}, log);
  const std::string text = csef::test::hardening_read(log);
  INFO(text);
  REQUIRE(WIFEXITED(c.status));
  REQUIRE(WEXITSTATUS(c.status) != 0);
  const std::size_t at = text.find("needs up to ");
  REQUIRE(at != std::string::npos);
  const double v = std::stod(text.substr(at + 12));
  REQUIRE(text.find(" MiB at its peak", at) != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "plan.h5"));
  return v;
}

// Bakes `config` to dir/out, which writes `outputs` (e.g. a.h5 gives a_right.h5, a_left.h5).
void memory_check_bake(const std::string& config, const fs::path& dir, const std::string& out,
                       const std::vector<std::string>& outputs) {
  const double planned = memory_planned_mib(config, dir);
  // The limit: the plan rounded up to a whole MiB. The bake must run, and stay under it.
  const auto limit_mib = static_cast<long>(std::ceil(planned)) + 1;
  const std::string log = (dir / "bake.log").string();
  const csef::test::HardeningChild c =
      csef::test::hardening_run_child({"bake", config, "--out", (dir / out).string(), "-q",
                                       "--max-memory", std::to_string(limit_mib) + "M"},
                                      log);
  INFO(csef::test::hardening_read(log));
  INFO("planned " << planned << " MiB, limit " << limit_mib << " MiB, peak "
                  << c.max_rss_kib / 1024.0 << " MiB");
  REQUIRE(WIFEXITED(c.status));
  REQUIRE(WEXITSTATUS(c.status) == 0);
  CHECK(c.max_rss_kib > 0);
  CHECK(c.max_rss_kib <= limit_mib * 1024);
  for (const std::string& o : outputs) CHECK(fs::exists(dir / o));
  // Under the peak by a megabyte less than the plan: refused, nothing written.
  for (const std::string& o : outputs) fs::remove(dir / o);
  const csef::test::HardeningChild refused = csef::test::hardening_run_child(
      {"bake", config, "--out", (dir / out).string(), "-q", "--max-memory",
       std::to_string(static_cast<long>(std::floor(planned)) - 1) + "M"},
      log);
  CHECK(WEXITSTATUS(refused.status) != 0);
  CHECK(csef::test::hardening_read(log).find("max_memory allows") != std::string::npos);
  for (const std::string& o : outputs) CHECK_FALSE(fs::exists(dir / o));
}

}  // namespace

TEST_CASE("bake --max-memory bounds the peak resident size of csef and tsef bakes",
          "[cli][hardening][memory]") {
  if (csef::test::kSanitized) return;  // ASan's shadow memory counts in ru_maxrss
  const auto dir = csef::test::scratch_dir("hardening_memory");
  SECTION("analytic CSEF, 4-DoF with gradients, 1.2 million nodes") {
    const std::string config = csef::test::write_text(
        dir / "c.ini", csef::test::hardening_arm4_config(
                           "csef", "[grid]\npoints = 33, 33, 33, 33\nstore_gradient = true\n"));
    memory_check_bake(config, dir, "c.h5", {"c.h5"});
  }
  SECTION("assessor region (distance transform), both arms") {
    const std::string config = csef::test::source_path("configs/s1_carrying.ini");
    memory_check_bake(config, dir, "a.h5", {"a_right.h5", "a_left.h5"});
  }
  SECTION("TSEF of the 4-DoF arm with both OctoMap trees") {
    const std::string config =
        csef::test::write_text(dir / "t.ini", csef::test::hardening_tsef4_config("0.03"));
    memory_check_bake(config, dir, "t.h5", {"t.h5", "t.ot", "t.color.ot"});
  }
}
