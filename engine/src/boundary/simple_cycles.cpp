// Path-graph reduction (seed 004, §IV-B and Fig. 4; Hanser et al. 1996). Every original edge starts as a
// path edge with no inner nodes. Removing node v joins each pair x–p1–v, v–p2–y of its path edges whose inner
// nodes are disjoint into x–p1–v–p2–y (Fig. 4a); when x = y the join is a simple cycle (Fig. 4b), reported
// and not kept. Each simple cycle is reported once: when the second-last of its nodes is removed, as the one
// join of the two path edges that by then make up the cycle.
#include "weft/engine/boundary/simple_cycles.hpp"

#include <algorithm>
#include <iterator>

#include "weft/core/error.hpp"

namespace weft::contour {
namespace {

struct PathEdge {
  int a = 0;  // the steps walk from node a ...
  int b = 0;  // ... to node b
  std::vector<CycleStep> steps;
  std::vector<int> inner;  // removed nodes the path passes through, sorted
  bool alive = true;
};

std::vector<CycleStep> reversed_steps(const std::vector<CycleStep>& steps) {
  std::vector<CycleStep> out(steps.rbegin(), steps.rend());
  for (CycleStep& s : out) s.reversed = !s.reversed;
  return out;
}

// The steps of p walked so that they end at (toward_end) or start from (!toward_end) node v.
std::vector<CycleStep> oriented(const PathEdge& p, int v, bool toward_end) {
  const bool as_is = toward_end ? p.b == v : p.a == v;
  return as_is ? p.steps : reversed_steps(p.steps);
}

bool disjoint(const std::vector<int>& x, const std::vector<int>& y) {
  for (std::size_t i = 0, j = 0; i < x.size() && j < y.size();) {
    if (x[i] == y[j]) return false;
    (x[i] < y[j]) ? ++i : ++j;
  }
  return true;
}

class PathGraph {
 public:
  PathGraph(int node_count, const std::vector<std::pair<int, int>>& edges)
      : incident_(static_cast<std::size_t>(node_count)),
        degree_(static_cast<std::size_t>(node_count), 0),
        removed_(static_cast<std::size_t>(node_count), false),
        original_(edges) {}

  void add(PathEdge p, std::vector<SimpleCycle>& cycles) {
    if (p.a == p.b) {
      cycles.push_back(to_cycle(p.steps));
      return;
    }
    const int id = static_cast<int>(paths_.size());
    for (int end : {p.a, p.b}) {
      incident_[static_cast<std::size_t>(end)].push_back(id);
      ++degree_[static_cast<std::size_t>(end)];
    }
    paths_.push_back(std::move(p));
  }

  // The live node of least path degree (lowest index among equals), or -1 when none is left.
  int least_degree_node() const {
    int best = -1;
    for (int v = 0; v < static_cast<int>(removed_.size()); ++v) {
      if (!removed_[static_cast<std::size_t>(v)] &&
          (best < 0 || degree_[static_cast<std::size_t>(v)] < degree_[static_cast<std::size_t>(best)]))
        best = v;
    }
    return best;
  }
  int degree(int v) const { return degree_[static_cast<std::size_t>(v)]; }

  // Fig. 4: joins every disjoint pair of v's path edges, then removes v and its path edges.
  void remove(int v, std::vector<SimpleCycle>& cycles) {
    std::vector<int> at_v;
    for (int id : incident_[static_cast<std::size_t>(v)])
      if (paths_[static_cast<std::size_t>(id)].alive) at_v.push_back(id);
    for (int id : at_v) kill(id);
    removed_[static_cast<std::size_t>(v)] = true;
    for (std::size_t i = 0; i < at_v.size(); ++i)
      for (std::size_t j = i + 1; j < at_v.size(); ++j) join(v, at_v[i], at_v[j], cycles);
  }

 private:
  void kill(int id) {
    PathEdge& p = paths_[static_cast<std::size_t>(id)];
    p.alive = false;
    --degree_[static_cast<std::size_t>(p.a)];
    --degree_[static_cast<std::size_t>(p.b)];
  }

  void join(int v, int id1, int id2, std::vector<SimpleCycle>& cycles) {
    // Copies: add() may grow paths_ and invalidate references into it.
    const PathEdge p1 = paths_[static_cast<std::size_t>(id1)], p2 = paths_[static_cast<std::size_t>(id2)];
    if (!disjoint(p1.inner, p2.inner)) return;
    PathEdge joined;
    joined.a = p1.a == v ? p1.b : p1.a;
    joined.b = p2.a == v ? p2.b : p2.a;
    joined.steps = oriented(p1, v, true);
    const std::vector<CycleStep> tail = oriented(p2, v, false);
    joined.steps.insert(joined.steps.end(), tail.begin(), tail.end());
    std::set_union(p1.inner.begin(), p1.inner.end(), p2.inner.begin(), p2.inner.end(),
                   std::back_inserter(joined.inner));
    joined.inner.insert(std::lower_bound(joined.inner.begin(), joined.inner.end(), v), v);
    add(std::move(joined), cycles);
  }

  SimpleCycle to_cycle(std::vector<CycleStep> steps) const {
    SimpleCycle c;
    for (const CycleStep& s : steps) {
      const auto& [from, to] = original_[static_cast<std::size_t>(s.edge)];
      c.nodes.push_back(s.reversed ? to : from);
    }
    c.steps = std::move(steps);
    return c;
  }

  std::vector<PathEdge> paths_;
  std::vector<std::vector<int>> incident_;
  std::vector<int> degree_;
  std::vector<bool> removed_;
  const std::vector<std::pair<int, int>>& original_;
};

}  // namespace

CycleSearch find_simple_cycles(int node_count, const std::vector<std::pair<int, int>>& edges, int max_edges) {
  require(node_count >= 0 && max_edges >= 0, ErrorCode::invalid_argument,
          "simple cycles of " + std::to_string(node_count) + " nodes with at most " + std::to_string(max_edges) +
              " path edges a node");
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [from, to] = edges[e];
    require(from >= 0 && to >= 0 && from < node_count && to < node_count, ErrorCode::invalid_argument,
            "edge " + std::to_string(e) + " joins nodes " + std::to_string(from) + " and " + std::to_string(to) +
                " of a graph with " + std::to_string(node_count));
  }
  CycleSearch result;
  PathGraph graph(node_count, edges);
  for (std::size_t e = 0; e < edges.size(); ++e)
    graph.add({edges[e].first, edges[e].second, {{static_cast<int>(e), false}}, {}, true}, result.cycles);
  for (int v = graph.least_degree_node(); v >= 0; v = graph.least_degree_node()) {
    if (graph.degree(v) > max_edges) {
      result = {false,
                "node " + std::to_string(v) + " has " + std::to_string(graph.degree(v)) +
                    " path edges, more than the limit of " + std::to_string(max_edges),
                {}};
      return result;
    }
    graph.remove(v, result.cycles);
  }
  return result;
}

CycleSearch find_simple_cycles(const ContourGraph& graph, int max_edges) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(graph.edges.size());
  for (const ContourEdge& e : graph.edges) edges.emplace_back(e.from, e.to);
  return find_simple_cycles(static_cast<int>(graph.nodes.size()), edges, max_edges);
}

std::vector<Pixel> cycle_pixels(const ContourGraph& graph, const SimpleCycle& cycle) {
  std::vector<Pixel> out;
  for (std::size_t i = 0; i < cycle.steps.size(); ++i) {
    const ContourEdge& e = graph.edges[static_cast<std::size_t>(cycle.steps[i].edge)];
    out.push_back(graph.nodes[static_cast<std::size_t>(cycle.nodes[i])]);
    if (cycle.steps[i].reversed)
      out.insert(out.end(), e.path.rbegin(), e.path.rend());
    else
      out.insert(out.end(), e.path.begin(), e.path.end());
  }
  return out;
}

}  // namespace weft::contour
