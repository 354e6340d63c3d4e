// Random forests and depth views for the ARF cross-check, tests and benchmarks (see arf_cases.hpp).
#include "weft/harness/check/arf_cases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::harness {
namespace {

float random_threshold(CaseRandom& random, arf::PixelTest test, arf::Channel channel) {
  if (random.chance(0.02)) return random.chance(0.5) ? 1e30f : -1e30f;
  if (random.chance(0.02)) return 0.0f;
  if (test == arf::PixelTest::one_pixel) return static_cast<float>(random.uniform(0.0, 0.05));
  const double spread = channel == arf::Channel::depth ? 0.4 : 0.05;
  return static_cast<float>(random.uniform(-spread, spread));
}

}  // namespace

arf::Node random_split(CaseRandom& random, const RandomForestShape& shape) {
  arf::Node n{};
  n.test = static_cast<std::uint8_t>(random.integer(0, arf::pixel_test_count - 1));
  n.channel = static_cast<std::uint8_t>(random.integer(0, arf::channel_count - 1));
  n.viewpoint = static_cast<std::uint8_t>(random.integer(0, shape.viewpoints - 1));
  // Box fractions reach a third beyond the garment; pixel·metre offsets ±80 px at 1 m. A few are far off.
  const double reach = shape.dense ? 80.0 : 0.35;
  for (float& u : n.u) {
    u = static_cast<float>(shape.dense ? random.uniform(-reach, reach) : random.uniform(-reach, 1.0 + reach));
    if (random.chance(0.01)) u = static_cast<float>(random.uniform(-1e6, 1e6));
  }
  n.threshold = random_threshold(random, static_cast<arf::PixelTest>(n.test), static_cast<arf::Channel>(n.channel));
  return n;
}

arf::Forest random_forest(CaseRandom& random, const RandomForestShape& shape) {
  arf::Forest forest;
  forest.viewpoints = shape.viewpoints;
  forest.tree_first.push_back(0);
  for (int t = 0; t < shape.trees; ++t) {
    const std::size_t root = forest.nodes.size();
    std::vector<int> depth{0};  // of the tree's nodes, breadth-first
    forest.nodes.push_back({});
    for (std::size_t i = 0; i < depth.size(); ++i) {
      const bool room = static_cast<int>(depth.size()) + 2 <= shape.max_nodes_per_tree;
      arf::Node& slot = forest.nodes[root + i];
      if (depth[i] >= shape.max_depth || !room || !random.chance(shape.split_chance)) {
        slot.left = -1;
        continue;
      }
      arf::Node split = random_split(random, shape);
      split.left = static_cast<std::int32_t>(root + depth.size());
      forest.nodes[root + i] = split;
      depth.insert(depth.end(), {depth[i] + 1, depth[i] + 1});
      forest.nodes.resize(root + depth.size());
    }
    forest.tree_first.push_back(static_cast<std::int32_t>(forest.nodes.size()));
  }
  return forest;
}

Image<float> random_view(CaseRandom& random, int width, int height, arf::GarmentBox& garment) {
  Image<float> view(width, height, arf::channel_count);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float background = random.chance(0.5) ? nan : static_cast<float>(random.uniform(2.5, 4.0));
  // An ellipse-ish garment: centre, half sizes, distance and a tilt of its surface.
  const double cx = random.uniform(0, width), cy = random.uniform(0, height);
  const double rx = random.uniform(0.5, std::max(1.0, width / 2.0)),
               ry = random.uniform(0.5, std::max(1.0, height / 2.0));
  const double distance = random.uniform(0.7, 2.0), tilt = random.uniform(-0.002, 0.002);
  const double holes = random.chance(0.5) ? random.uniform(0.0, 0.1) : 0.0;
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double dx = (x - cx) / rx, dy = (y - cy) / ry;
      const double r2 = dx * dx + dy * dy;
      float d = background;
      if (r2 <= 1.0) {
        d = static_cast<float>(distance - 0.1 * std::sqrt(1.0 - r2) + tilt * (x - cx) + random.uniform(-0.003, 0.003));
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      }
      if (random.chance(holes)) d = nan;
      view.at(x, y, 0) = d;
      view.at(x, y, 1) = std::isnan(d) ? nan : static_cast<float>(random.uniform(-0.05, 0.05) * (r2 <= 1.0 ? 1 : 0.1));
    }
  }
  // Extreme depths the sensor should never give but a caller might: each kind at a few pixels.
  if (random.chance(0.3)) {
    for (float extreme : {1e-30f, 1e30f, -1.0f, std::numeric_limits<float>::infinity(), 0.0f}) {
      for (int k = 0; k < 3; ++k) {
        view.at(static_cast<int>(random.integer(0, width - 1)), static_cast<int>(random.integer(0, height - 1)), 0) =
            extreme;
      }
    }
  }
  if (x1 < 0)
    garment = {0, 0, width, height};  // no garment pixel: the whole view
  else
    garment = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  return view;
}

}  // namespace weft::harness
