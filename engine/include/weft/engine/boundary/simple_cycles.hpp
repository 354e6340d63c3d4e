// Every simple cycle of a multigraph by path-graph reduction (seed 004, §IV-B, after Hanser, Jauffret and
// Kaufmann, "A new algorithm for exhaustive ring perception in a molecular graph", 1996): the boundary of a
// garment's opening is one of the simple cycles of the contour graph, chords (wrinkles) included, so all of
// them are needed, not only the chordless ones.
//
// A simple cycle is a closed walk that repeats no edge and no node except its start; in a multigraph two
// parallel edges form one, and a loop (an edge from a node to itself) is one on its own. A simple cycle is
// therefore identified by its set of edges.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "weft/engine/boundary/contour_graph.hpp"

namespace weft::contour {

// The paper's Θ: a node with more path edges than this ends the search (the count of pairs to join grows
// with its square, and in practice it only happens when fast motion smears the temporally smoothed edges).
inline constexpr int max_path_edges_per_node = 250;

// One edge of the graph, walked in a direction.
struct CycleStep {
  int edge = 0;           // index into the edge list
  bool reversed = false;  // walked from its `to` node to its `from` node
};

struct SimpleCycle {
  std::vector<CycleStep> steps;  // consecutive: each step ends at the node the next one starts from
  std::vector<int> nodes;        // the start node of each step, so nodes.size() == steps.size()
};

struct CycleSearch {
  bool complete = true;             // false: the search gave up and `cycles` is empty
  std::string gave_up_reason;       // why, when !complete
  std::vector<SimpleCycle> cycles;  // each simple cycle once
};

// Finds every simple cycle of the multigraph with `node_count` nodes and the edges (from, to). Repeatedly
// removes the node of least path degree (ties: the lower index), joining every pair of its path edges whose
// inner nodes are disjoint into one path edge; a joined path whose two ends meet is a simple cycle. Gives up
// (complete = false) when the node to remove has more than `max_edges` path edges. Throws
// weft::Error(invalid_argument) for an edge naming a node outside [0, node_count) or a negative max_edges.
CycleSearch find_simple_cycles(int node_count, const std::vector<std::pair<int, int>>& edges,
                               int max_edges = max_path_edges_per_node);

// The same on a contour graph's nodes and edges.
CycleSearch find_simple_cycles(const ContourGraph& graph, int max_edges = max_path_edges_per_node);

// The pixels of a cycle of `graph` in walking order: each node pixel followed by the path of its step.
std::vector<Pixel> cycle_pixels(const ContourGraph& graph, const SimpleCycle& cycle);

}  // namespace weft::contour
