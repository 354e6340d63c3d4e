// Structural checks of a flat Active Random Forest, which every traversal relies on.
#include "weft/core/arf_forest.hpp"

#include <algorithm>
#include <cmath>

#include "weft/core/error.hpp"

namespace weft::arf {
namespace {

std::string where(int tree, std::size_t node) {
  return "forest tree " + std::to_string(tree) + " node " + std::to_string(node);
}

void validate_node(const Forest& forest, int tree, std::size_t i, std::size_t end) {
  const Node& n = forest.nodes[i];
  if (n.is_leaf()) {
    require(n.left == -1, ErrorCode::invalid_argument, where(tree, i) + ": a leaf's child index must be -1");
    return;
  }
  // Children strictly after their parent and inside the tree: traversal always moves forward, so it ends.
  require(static_cast<std::size_t>(n.left) > i && static_cast<std::size_t>(n.left) + 1 < end,
          ErrorCode::invalid_argument,
          where(tree, i) + ": children " + std::to_string(n.left) + "," + std::to_string(n.left + 1) +
              " are not after it inside its tree (which ends at " + std::to_string(end) + ")");
  require(n.test < pixel_test_count, ErrorCode::invalid_argument,
          where(tree, i) + ": unknown pixel test " + std::to_string(n.test));
  require(n.channel < channel_count, ErrorCode::invalid_argument,
          where(tree, i) + ": unknown channel " + std::to_string(n.channel));
  require(n.viewpoint < forest.viewpoints, ErrorCode::invalid_argument,
          where(tree, i) + ": viewpoint " + std::to_string(n.viewpoint) + " of " + std::to_string(forest.viewpoints));
  require(std::isfinite(n.threshold) &&
              std::all_of(std::begin(n.u), std::end(n.u), [](float u) { return std::isfinite(u); }),
          ErrorCode::invalid_argument, where(tree, i) + ": non-finite threshold or offset");
}

}  // namespace

void validate(const Forest& forest) {
  require(forest.viewpoints >= 1 && forest.viewpoints <= 256, ErrorCode::invalid_argument,
          "forest with " + std::to_string(forest.viewpoints) + " viewpoints (1 to 256)");
  require(forest.trees() >= 1, ErrorCode::invalid_argument, "forest without trees");
  require(forest.tree_first.front() == 0 && static_cast<std::size_t>(forest.tree_first.back()) == forest.nodes.size(),
          ErrorCode::invalid_argument,
          "forest tree offsets do not cover its " + std::to_string(forest.nodes.size()) + " nodes");
  for (int t = 0; t < forest.trees(); ++t) {
    const std::int32_t first = forest.tree_first[t], end = forest.tree_first[t + 1];
    require(first < end, ErrorCode::invalid_argument, "forest tree " + std::to_string(t) + " has no nodes");
    require(end - first <= max_tree_nodes, ErrorCode::invalid_argument,
            "forest tree " + std::to_string(t) + " has " + std::to_string(end - first) + " nodes (at most " +
                std::to_string(max_tree_nodes) + ")");
    for (std::int32_t i = first; i < end; ++i) validate_node(forest, t, static_cast<std::size_t>(i), end);
  }
}

int max_depth(const Forest& forest) {
  std::vector<int> depth(forest.nodes.size(), 0);
  int deepest = 0;
  for (std::size_t i = 0; i < forest.nodes.size(); ++i) {
    const Node& n = forest.nodes[i];
    if (n.is_leaf()) {
      deepest = std::max(deepest, depth[i]);
      continue;
    }
    depth[static_cast<std::size_t>(n.left)] = depth[i] + 1;
    depth[static_cast<std::size_t>(n.left) + 1] = depth[i] + 1;
  }
  return deepest;
}

}  // namespace weft::arf
