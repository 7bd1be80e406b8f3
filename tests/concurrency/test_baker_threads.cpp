// The baker's OpenMP code on several threads: every parallel loop (parallel_rows of the CSEF,
// region and TSEF bakes, the distance transform's passes and its region fix-ups) and the
// shared progress bar. Each result is compared bit for bit with a one-thread run, so the
// tests hold in any build; their real purpose is the ThreadSanitizer build (.ci/tsan), which
// reports any data race these loops have. Grids are small: TSan runs code 5-15x slower.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include "csef/baker/bake_csef.hpp"
#include "csef/baker/bake_region.hpp"
#include "csef/baker/bake_tsef.hpp"
#include "csef/baker/distance_transform.hpp"
#include "csef/baker/parallel_nodes.hpp"
#include "csef/baker/progress.hpp"
#include "csef/fields/presets.hpp"
#include "csef/fields/tsef_presets.hpp"

using namespace csef;

namespace {

constexpr int kBakerThreadsCount = 4;  // more threads than the 2 cores: more interleavings

template <class T>
bool baker_threads_same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

baker::GridSpec baker_threads_grid(double lo, double hi, std::vector<int> counts) {
  const int d = static_cast<int>(counts.size());
  return baker::make_grid(fields::JointVector::Constant(d, lo),
                          fields::JointVector::Constant(d, hi), counts)
      .value();
}

}  // namespace

TEST_CASE("concurrency: a CSEF bake on 4 threads equals the 1-thread bake", "[concurrency]") {
  const auto f = fields::paper_planar2_csef();
  const baker::GridSpec g = baker_threads_grid(-3.0, 3.0, {41, 37});
  baker::BakeOptions one, many;
  one.quiet = many.quiet = true;
  one.threads = 1;
  many.threads = kBakerThreadsCount;
  auto a = baker::bake_csef(f, g, one);
  auto b = baker::bake_csef(f, g, many);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b->stats.threads == kBakerThreadsCount);
  CHECK(baker_threads_same_bits(a->values, b->values));
  CHECK(baker_threads_same_bits(a->gradients, b->gradients));
  CHECK(a->stats.inside_nodes == b->stats.inside_nodes);  // atomic sums across threads
  CHECK(a->stats.inside_nodes > 0);
}

TEST_CASE("concurrency: a region bake (level sampling, distance transform) on 4 threads",
          "[concurrency]") {
  // Omega: the disc of radius 1 about (0.3, -0.2); level = |q - c|^2 - 1.
  const baker::LevelFunction level = [](const fields::JointVector& q) {
    return (q[0] - 0.3) * (q[0] - 0.3) + (q[1] + 0.2) * (q[1] + 0.2) - 1.0;
  };
  const fields::JointVector w = fields::JointVector::Constant(2, 1.0);
  const baker::GridSpec g = baker_threads_grid(-2.5, 2.5, {45, 43});
  baker::BakeOptions one, many;
  one.quiet = many.quiet = true;
  one.threads = 1;
  many.threads = kBakerThreadsCount;
  one.store_gradient = many.store_gradient = true;
  for (const bool signed_inside : {false, true}) {
    auto a = baker::bake_level_region(level, w, signed_inside, g, one);
    auto b = baker::bake_level_region(level, w, signed_inside, g, many);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(baker_threads_same_bits(a->values, b->values));
    CHECK(baker_threads_same_bits(a->gradients, b->gradients));
    CHECK(a->stats.inside_nodes == b->stats.inside_nodes);
  }
  // A non-finite level is found by whichever thread meets it first (an atomic exchange).
  const baker::LevelFunction bad = [](const fields::JointVector& q) {
    return q[0] > 1.0 ? NAN : q[0];
  };
  auto e = baker::bake_level_region(bad, w, false, g, many);
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().find("not finite") != std::string::npos);
}

TEST_CASE("concurrency: the squared distance transform on 4 threads (3-D, several passes)",
          "[concurrency]") {
  const baker::GridSpec g = baker_threads_grid(-1.0, 1.0, {17, 19, 15});
  std::vector<double> f(g.node_count(), INFINITY);
  for (std::size_t i = 0; i < f.size(); i += 97) f[i] = 0.01 * static_cast<double>(i % 13);
  auto a = baker::squared_distance_transform(g, f, {1.0, 0.5, 2.0}, 1);
  auto b = baker::squared_distance_transform(g, f, {1.0, 0.5, 2.0}, kBakerThreadsCount);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(baker_threads_same_bits(a.value(), b.value()));
}

TEST_CASE("concurrency: a TSEF bake on 4 threads equals the 1-thread bake", "[concurrency]") {
  const auto def = fields::paper_planar2_tsef();
  auto g = baker::tsef_grid(def, 0.1);
  REQUIRE(g.ok());
  baker::TsefBakeOptions one, many;
  one.quiet = many.quiet = true;
  one.threads = 1;
  many.threads = kBakerThreadsCount;
  auto a = baker::bake_tsef(def, *g, one);
  auto b = baker::bake_tsef(def, *g, many);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(baker_threads_same_bits(a->value, b->value));
  CHECK(baker_threads_same_bits(a->q_star, b->q_star));
  CHECK(baker_threads_same_bits(a->gradient, b->gradient));
  CHECK(baker_threads_same_bits(a->reachable, b->reachable));
  // Statistics merged under the mutex once per row.
  CHECK(a->stats.reachable_voxels == b->stats.reachable_voxels);
  CHECK(a->stats.branch_histogram == b->stats.branch_histogram);
  CHECK(a->stats.reachable_voxels > 0);
}

TEST_CASE("concurrency: the progress bar shared by the workers counts every row once",
          "[concurrency]") {
  const baker::GridSpec g = baker_threads_grid(0.0, 1.0, {64, 8});
  // Enabled, so that workers race for the redraw lock; it draws on stderr.
  baker::Progress progress("concurrency test", g.node_count(), true);
  std::vector<int> hits(g.node_count(), 0);
  baker::parallel_rows(g, kBakerThreadsCount, progress, [&](std::uint64_t first, std::uint64_t n) {
    for (std::uint64_t i = first; i < first + n; ++i) ++hits[i];
  });
  progress.finish();
  for (int h : hits) REQUIRE(h == 1);
}
