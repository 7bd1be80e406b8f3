// A* over task-space voxels against an independent O(N^2) Dijkstra on small random graphs
// (2-D 8-connected and 3-D 26-connected), and its failure statuses.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "csef/planner/grid_astar.hpp"

using namespace csef;
using planner::AstarStatus;

namespace {

planner::TsefGraph random_graph(std::vector<int> counts, double blocked, unsigned seed) {
  planner::TsefGraph g;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t d = 0; d < counts.size(); ++d)
    g.axes.push_back({-0.3 * (d + 1), 0.5 + 0.1 * d, counts[d]});  // unequal spacings
  g.dof = 2;
  const std::size_t n = g.voxel_count();
  for (std::size_t i = 0; i < n; ++i) {
    g.value.push_back(static_cast<float>(3.0 * u(rng) - 0.3));  // some negative (signed)
    g.reachable.push_back(u(rng) < blocked ? 0 : 1);
    g.q_star.push_back(0.0f);
    g.q_star.push_back(0.0f);
  }
  g.reachable[0] = 1;  // half the trials start there
  return g;
}

// Coordinates of voxel i, and the edge cost written out from the definition.
std::vector<int> cell(const planner::TsefGraph& g, std::size_t i) {
  std::vector<int> c(g.axes.size());
  for (int d = static_cast<int>(g.axes.size()) - 1; d >= 0; --d) {
    c[d] = static_cast<int>(i % g.axes[d].count);
    i /= g.axes[d].count;
  }
  return c;
}

// Dijkstra by linear scan, neighbours found by comparing cell coordinates.
std::vector<double> dijkstra(const planner::TsefGraph& g, std::size_t s, double lambda) {
  const std::size_t n = g.voxel_count();
  std::vector<double> dist(n, INFINITY);
  std::vector<bool> done(n, false);
  dist[s] = 0;
  for (;;) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && std::isfinite(dist[i]) && (u == n || dist[i] < dist[u])) u = i;
    if (u == n) break;
    done[u] = true;
    const auto cu = cell(g, u);
    for (std::size_t v = 0; v < n; ++v) {
      if (v == u || !g.reachable[v]) continue;
      const auto cv = cell(g, v);
      bool adjacent = true;
      double len2 = 0;
      for (std::size_t d = 0; d < cu.size(); ++d) {
        adjacent = adjacent && std::abs(cu[d] - cv[d]) <= 1;
        len2 += std::pow((cu[d] - cv[d]) * g.axes[d].spacing(), 2);
      }
      if (!adjacent) continue;
      const double w = std::sqrt(len2) + lambda * std::max(0.0, double(g.value[v]));
      dist[v] = std::min(dist[v], dist[u] + w);
    }
  }
  return dist;
}

void check_against_dijkstra(const planner::TsefGraph& g, double lambda, unsigned seed) {
  planner::AstarSearch search;
  const std::vector<double> ref_from_0 = dijkstra(g, 0, lambda);
  std::mt19937 rng(seed);
  const std::size_t n = g.voxel_count();
  int found = 0, no_path = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t s = trial % 2 ? 0 : rng() % n, e = rng() % n;
    const std::vector<double> ref = s == 0 ? ref_from_0 : dijkstra(g, s, lambda);
    const planner::AstarResult r = search.run(g, s, e, {lambda, 1000000});
    if (!g.reachable[s] || !std::isfinite(ref[e])) {
      CHECK(r.status == AstarStatus::NoPath);
      ++no_path;
      continue;
    }
    REQUIRE(r.status == AstarStatus::Found);
    ++found;
    CHECK(r.cost == Approx(ref[e]).epsilon(1e-12));
    // The path is a chain of neighbours from s to e whose edge costs add up to its cost.
    REQUIRE(!r.path.empty());
    CHECK(r.path.front() == s);
    CHECK(r.path.back() == e);
    double sum = 0;
    for (std::size_t k = 1; k < r.path.size(); ++k) {
      CHECK(g.reachable[r.path[k]] == 1);
      sum += planner::edge_cost(g, r.path[k - 1], r.path[k], lambda);
    }
    CHECK(sum == Approx(r.cost).epsilon(1e-12));
  }
  CHECK(found > 10);
  CHECK(found + no_path == 40);
}

}  // namespace

TEST_CASE("A* 2-D 8-connected: optimal cost equals Dijkstra's") {
  for (double lambda : {0.0, 0.02, 1.0})
    check_against_dijkstra(random_graph({13, 9}, 0.25, 3), lambda, 5);
}

TEST_CASE("A* 3-D 26-connected: optimal cost equals Dijkstra's") {
  check_against_dijkstra(random_graph({6, 5, 7}, 0.3, 4), 0.05, 6);
}

TEST_CASE("A*: a wall gives NoPath, the expansion cap MaxExpansions, bad input InvalidInput") {
  planner::TsefGraph g = random_graph({10, 10}, 0.0, 9);
  for (int y = 0; y < 10; ++y) g.reachable[5 * 10 + y] = 0;  // row x = 5 blocked
  planner::AstarSearch search;
  CHECK(search.run(g, 0, 99, {}).status == AstarStatus::NoPath);
  g.reachable[5 * 10 + 3] = 1;  // one gap
  const auto r = search.run(g, 0, 99, {});
  REQUIRE(r.status == AstarStatus::Found);
  bool through_gap = false;
  for (std::size_t v : r.path) through_gap = through_gap || v == 53;
  CHECK(through_gap);
  CHECK(search.run(g, 0, 99, {0.02, 3}).status == AstarStatus::MaxExpansions);
  CHECK(search.run(g, 0, 100, {}).status == AstarStatus::InvalidInput);
  CHECK(search.run(g, 0, 99, {-1.0, 10}).status == AstarStatus::InvalidInput);
  CHECK(search.run(g, 0, 99, {NAN, 10}).status == AstarStatus::InvalidInput);
  // Reuse after a failure gives the same answer as a fresh search.
  planner::AstarSearch fresh;
  CHECK(search.run(g, 0, 99, {}).cost == fresh.run(g, 0, 99, {}).cost);
  CHECK(search.run(g, 7, 7, {}).path.size() == 1);
}
