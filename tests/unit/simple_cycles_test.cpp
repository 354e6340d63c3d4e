// Simple cycles by path-graph reduction (seed 004, §IV-B) against a brute-force enumerator: on complete
// graphs, grids, theta graphs and multigraphs both must give exactly the same set of cycles (as edge sets),
// and every reported cycle must be a closed walk that repeats no node.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "weft/core/error.hpp"
#include "weft/engine/boundary/simple_cycles.hpp"

namespace weft {
namespace {

using Edges = std::vector<std::pair<int, int>>;
using EdgeSet = std::vector<int>;  // sorted edge indices

// A subset of edges is a simple cycle iff it is connected and every node it touches has degree 2 in it
// (a loop counts twice). Enumerates all 2^m subsets, so m stays small.
bool is_simple_cycle(int n, const Edges& edges, std::uint32_t subset) {
  std::vector<int> degree(static_cast<std::size_t>(n), 0), parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v) v = parent[static_cast<std::size_t>(v)];
    return v;
  };
  int touched = 0, components = 0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!(subset >> e & 1u)) continue;
    const auto [a, b] = edges[e];
    for (int v : {a, b}) touched += degree[static_cast<std::size_t>(v)]++ == 0 ? 1 : 0;
    const int ra = find(a), rb = find(b);
    if (ra != rb) parent[static_cast<std::size_t>(ra)] = rb;
  }
  for (int v = 0; v < n; ++v) {
    const int d = degree[static_cast<std::size_t>(v)];
    if (d != 0 && d != 2) return false;
    if (d != 0 && find(v) == v) ++components;
  }
  return touched > 0 && components == 1;
}

std::set<EdgeSet> brute_force_cycles(int n, const Edges& edges) {
  std::set<EdgeSet> out;
  for (std::uint32_t subset = 1; subset < (1u << edges.size()); ++subset) {
    if (!is_simple_cycle(n, edges, subset)) continue;
    EdgeSet s;
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (subset >> e & 1u) s.push_back(static_cast<int>(e));
    out.insert(s);
  }
  return out;
}

// The reported cycles as edge sets, after checking each is a closed walk without repeated nodes.
std::set<EdgeSet> reduced_cycles(int n, const Edges& edges) {
  const contour::CycleSearch search = contour::find_simple_cycles(n, edges);
  EXPECT_TRUE(search.complete) << search.gave_up_reason;
  std::set<EdgeSet> out;
  for (const contour::SimpleCycle& c : search.cycles) {
    EXPECT_EQ(c.nodes.size(), c.steps.size());
    for (std::size_t i = 0; i < c.steps.size(); ++i) {
      const auto [from, to] = edges[static_cast<std::size_t>(c.steps[i].edge)];
      const int start = c.steps[i].reversed ? to : from, end = c.steps[i].reversed ? from : to;
      EXPECT_EQ(start, c.nodes[i]);
      EXPECT_EQ(end, c.nodes[(i + 1) % c.nodes.size()]);
    }
    EXPECT_EQ(std::set<int>(c.nodes.begin(), c.nodes.end()).size(), c.nodes.size()) << "a node repeats";
    EdgeSet s;
    for (const contour::CycleStep& step : c.steps) s.push_back(step.edge);
    std::sort(s.begin(), s.end());
    EXPECT_TRUE(out.insert(s).second) << "a cycle reported twice";
  }
  EXPECT_EQ(out.size(), search.cycles.size());
  return out;
}

Edges complete_graph(int n) {
  Edges e;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) e.emplace_back(a, b);
  return e;
}

Edges grid(int w, int h) {
  Edges e;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) e.emplace_back(y * w + x, y * w + x + 1);
      if (y + 1 < h) e.emplace_back(y * w + x, (y + 1) * w + x);
    }
  return e;
}

// Two poles joined by `arms` paths of `length` edges each (a theta graph for arms = 3).
std::pair<int, Edges> theta(int arms, int length) {
  Edges e;
  int n = 2;
  for (int a = 0; a < arms; ++a) {
    int previous = 0;
    for (int k = 1; k < length; ++k) {
      e.emplace_back(previous, n);
      previous = n++;
    }
    e.emplace_back(previous, 1);
  }
  return {n, e};
}

void expect_agreement(int n, const Edges& edges) { EXPECT_EQ(reduced_cycles(n, edges), brute_force_cycles(n, edges)); }

TEST(SimpleCycles, CompleteGraphsHaveTheKnownCounts) {
  // Simple cycles of K_n: sum over k = 3..n of n! / ((n − k)! · 2k) = 1, 7, 37, 197 for n = 3…6.
  const std::vector<std::size_t> known{1, 7, 37, 197};
  for (int n = 3; n <= 6; ++n) {
    const Edges edges = complete_graph(n);
    const std::set<EdgeSet> found = reduced_cycles(n, edges);
    EXPECT_EQ(found.size(), known[static_cast<std::size_t>(n - 3)]) << "K" << n;
    EXPECT_EQ(found, brute_force_cycles(n, edges)) << "K" << n;
  }
}

TEST(SimpleCycles, GridsAgreeWithBruteForce) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{2, 2}, {3, 3}, {3, 4}, {2, 6}, {3, 5}})
    expect_agreement(w * h, grid(w, h));
}

TEST(SimpleCycles, ThetaGraphsAgreeWithBruteForce) {
  for (int arms = 2; arms <= 5; ++arms) {
    const auto [n, edges] = theta(arms, 3);
    const std::set<EdgeSet> found = reduced_cycles(n, edges);
    EXPECT_EQ(found.size(), static_cast<std::size_t>(arms * (arms - 1) / 2));
    EXPECT_EQ(found, brute_force_cycles(n, edges));
  }
}

TEST(SimpleCycles, MultigraphsWithParallelEdgesAndLoopsAgreeWithBruteForce) {
  // Two nodes with three parallel edges (the contour graph's theta), a loop, and a triangle with a doubled side.
  EXPECT_EQ(reduced_cycles(2, {{0, 1}, {0, 1}, {1, 0}}).size(), 3u);
  const Edges mixed{{0, 1}, {0, 1}, {1, 2}, {2, 0}, {2, 2}, {2, 3}, {3, 0}, {3, 3}, {1, 3}};
  expect_agreement(4, mixed);
  std::mt19937 rng(6);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 6);
    Edges edges(2 + rng() % 15);
    for (auto& [a, b] : edges) {
      a = static_cast<int>(rng() % static_cast<unsigned>(n));
      b = static_cast<int>(rng() % static_cast<unsigned>(n));
    }
    SCOPED_TRACE("random multigraph " + std::to_string(trial));
    expect_agreement(n, edges);
  }
}

TEST(SimpleCycles, GivesUpAboveTheta) {
  const Edges bundle(contour::max_path_edges_per_node + 1, {0, 1});
  const contour::CycleSearch search = contour::find_simple_cycles(2, bundle);
  EXPECT_FALSE(search.complete);
  EXPECT_TRUE(search.cycles.empty());
  EXPECT_NE(search.gave_up_reason.find("251 path edges"), std::string::npos) << search.gave_up_reason;
  EXPECT_NE(search.gave_up_reason.find("250"), std::string::npos) << search.gave_up_reason;
  // At exactly Θ the search still runs: every pair of the 250 parallel edges is a cycle.
  const Edges at_limit(contour::max_path_edges_per_node, {0, 1});
  EXPECT_EQ(contour::find_simple_cycles(2, at_limit).cycles.size(), 250u * 249u / 2u);
}

TEST(SimpleCycles, BadEdgesAreErrors) {
  EXPECT_THROW(contour::find_simple_cycles(2, {{0, 2}}), Error);
  EXPECT_THROW(contour::find_simple_cycles(2, {{-1, 0}}), Error);
  EXPECT_THROW(contour::find_simple_cycles(2, {}, -1), Error);
  EXPECT_TRUE(contour::find_simple_cycles(0, {}).cycles.empty());
}

TEST(SimpleCycles, ContourGraphCyclePixelsCloseUp) {
  // A theta drawn as a contour graph: nodes at the two poles, three parallel edges; each cycle's pixels
  // form one closed 8-connected chain.
  contour::ContourGraph g;
  g.nodes = {{5, 0}, {5, 4}};
  for (int x : {3, 5, 7}) {
    contour::ContourEdge e{0, 1, {}};
    for (int y = 1; y <= 3; ++y) e.path.push_back({x == 5 ? 5 : (y == 2 ? x : (x + 5) / 2), y});
    g.edges.push_back(e);
  }
  const contour::CycleSearch search = contour::find_simple_cycles(g);
  ASSERT_EQ(search.cycles.size(), 3u);
  for (const contour::SimpleCycle& c : search.cycles) {
    const std::vector<contour::Pixel> px = contour::cycle_pixels(g, c);
    ASSERT_EQ(px.size(), 8u);
    for (std::size_t i = 0; i < px.size(); ++i) {
      const contour::Pixel a = px[i], b = px[(i + 1) % px.size()];
      EXPECT_LE(std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)), 1);
    }
  }
}

}  // namespace
}  // namespace weft
