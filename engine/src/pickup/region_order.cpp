// Region ordering of grasp candidates (see the header).
#include "weft/engine/pickup/region_order.hpp"

#include <algorithm>
#include <map>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

bool near_border(ConstImageView<std::int32_t> labels, int x, int y, int border_px) {
  const std::int32_t own = labels.at(x, y);
  for (int v = std::max(0, y - border_px); v <= std::min(labels.height - 1, y + border_px); ++v) {
    for (int u = std::max(0, x - border_px); u <= std::min(labels.width - 1, x + border_px); ++u) {
      if (labels.at(u, v) != own) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<RankedGrasp> order_by_region(const std::vector<GraspCandidate>& candidates,
                                         ConstImageView<std::int32_t> labels, int border_px) {
  require(border_px >= 0, ErrorCode::invalid_argument, "region border must be ≥ 0 px");
  require(!labels.empty(), ErrorCode::invalid_argument, "region ordering needs a label image");
  std::map<std::int32_t, std::vector<GraspCandidate>> by_region;
  std::map<std::int32_t, float> highest;
  for (const GraspCandidate& c : candidates) {
    const int x = c.point.x, y = c.point.y;
    require(x >= 0 && y >= 0 && x < labels.width && y < labels.height, ErrorCode::size_mismatch,
            "grasp candidate outside the label image");
    if (near_border(labels, x, y, border_px)) continue;
    const std::int32_t region = labels.at(x, y);
    by_region[region].push_back(c);
    auto [it, fresh] = highest.emplace(region, c.height_m);
    if (!fresh) it->second = std::max(it->second, c.height_m);
  }
  std::vector<std::int32_t> regions;
  for (const auto& entry : by_region) regions.push_back(entry.first);
  std::stable_sort(regions.begin(), regions.end(),
                   [&](std::int32_t a, std::int32_t b) { return highest[a] > highest[b]; });
  std::vector<RankedGrasp> ranked;
  for (std::int32_t region : regions) {
    for (const GraspCandidate& c : by_region[region]) ranked.push_back({c, region});
  }
  return ranked;
}

}  // namespace weft::engine
