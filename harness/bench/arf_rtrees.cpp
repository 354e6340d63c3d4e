// OpenCV RTrees as ARF's peer: features from a test pool, and the conversion into weft's flat layout.
#include "weft/harness/bench/arf_rtrees.hpp"

#include <cmath>
#include <deque>

#include "weft/core/error.hpp"
#include "weft/reference/arf.hpp"

namespace weft::harness {

cv::Mat pixel_features(const std::vector<arf::Node>& pool, ConstImageView<float> view, std::vector<cv::Point>* pixels) {
  std::vector<float> values;
  int rows = 0;
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const float depth = view.at(x, y, static_cast<int>(arf::Channel::depth));
      if (!(std::isfinite(depth) && depth > 0.0f)) continue;
      for (const arf::Node& n : pool) values.push_back(reference::arf_pixel_test(n, view, x, y, 1.0f / depth));
      if (pixels) pixels->emplace_back(x, y);
      ++rows;
    }
  }
  return cv::Mat(rows, static_cast<int>(pool.size()), CV_32F, values.data()).clone();
}

arf::Forest forest_from_rtrees(const cv::ml::RTrees& rtrees, const std::vector<arf::Node>& pool,
                               std::vector<int>& leaf_class) {
  const std::vector<cv::ml::DTrees::Node>& nodes = rtrees.getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = rtrees.getSplits();
  arf::Forest forest;
  forest.tree_first.push_back(0);
  leaf_class.clear();
  for (int root : rtrees.getRoots()) {
    // Breadth-first: OpenCV node indices in the order weft stores them; children are appended as a pair.
    std::deque<int> queue{root};
    const std::size_t first = forest.nodes.size();
    std::size_t next_free = first + 1;
    for (; !queue.empty(); queue.pop_front()) {
      const cv::ml::DTrees::Node& cv_node = nodes[static_cast<std::size_t>(queue.front())];
      arf::Node n{};
      leaf_class.push_back(static_cast<int>(std::lround(cv_node.value)));
      if (cv_node.split < 0) {
        n.left = -1;
        forest.nodes.push_back(n);
        continue;
      }
      const cv::ml::DTrees::Split& split = splits[static_cast<std::size_t>(cv_node.split)];
      require(split.varIdx >= 0 && split.varIdx < static_cast<int>(pool.size()), ErrorCode::invalid_argument,
              "RTrees split on variable " + std::to_string(split.varIdx) + " outside the test pool");
      n = pool[static_cast<std::size_t>(split.varIdx)];
      n.threshold = split.c;
      n.left = static_cast<std::int32_t>(next_free);
      next_free += 2;
      forest.nodes.push_back(n);
      queue.push_back(split.inversed ? cv_node.right : cv_node.left);
      queue.push_back(split.inversed ? cv_node.left : cv_node.right);
    }
    forest.tree_first.push_back(static_cast<std::int32_t>(forest.nodes.size()));
  }
  return forest;
}

}  // namespace weft::harness
