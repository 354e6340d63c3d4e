// Moore-neighbour tracing (moore_contour.hpp) on the largest region found by OpenCV's connected components.
#include "weft/engine/folding/moore_contour.hpp"

#include <array>
#include <opencv2/imgproc.hpp>

namespace weft::folding {
namespace {

// The 8 neighbours clockwise on the screen (y down), starting west.
constexpr std::array<contour::Pixel, 8> around{{{-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}}};

int direction_of(const contour::Pixel& from, const contour::Pixel& to) {
  for (int d = 0; d < 8; ++d) {
    if (from.x + around[d].x == to.x && from.y + around[d].y == to.y) return d;
  }
  return 0;
}

}  // namespace

Image<std::uint8_t> largest_region(ConstImageView<std::uint8_t> mask) {
  Image<std::uint8_t> out(mask.width, mask.height, 1);
  cv::Mat binary(mask.height, mask.width, CV_8U);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) binary.at<std::uint8_t>(y, x) = mask.at(x, y) != 0 ? 1 : 0;
  }
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int l = 1; l < count; ++l) {
    if (best == 0 || stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = l;
  }
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) out.at(x, y) = best != 0 && labels.at<int>(y, x) == best ? 255 : 0;
  }
  return out;
}

std::vector<contour::Pixel> moore_contour(ConstImageView<std::uint8_t> mask) {
  const Image<std::uint8_t> region = largest_region(mask);
  const auto inside = [&](const contour::Pixel& p) {
    return p.x >= 0 && p.y >= 0 && p.x < region.width() && p.y < region.height() && region.at(p.x, p.y) != 0;
  };
  std::vector<contour::Pixel> border;
  contour::Pixel start{-1, -1};
  for (int y = 0; y < region.height() && start.x < 0; ++y) {
    for (int x = 0; x < region.width() && start.x < 0; ++x) {
      if (region.at(x, y) != 0) start = {x, y};
    }
  }
  if (start.x < 0) return border;
  // Entered from the west: the raster scan found nothing there.
  contour::Pixel at = start;
  int backtrack = 0;
  border.push_back(start);
  // Every border pixel is visited at most four times (once per side it borders), so this bounds the walk.
  const std::size_t most = 4 * static_cast<std::size_t>(region.width()) * static_cast<std::size_t>(region.height());
  while (border.size() < most) {
    int found = -1;
    for (int k = 1; k <= 8 && found < 0; ++k) {
      const int d = (backtrack + k) % 8;
      if (inside({at.x + around[d].x, at.y + around[d].y})) found = d;
    }
    if (found < 0) break;  // a single pixel
    const contour::Pixel next{at.x + around[found].x, at.y + around[found].y};
    // Back at the start and about to repeat the first step: the border is closed (the stopping rule of
    // Gonzalez & Woods, which unlike "back at the start" also closes borders that pass the start twice).
    if (at == start && border.size() > 1 && next == border[1]) break;
    const contour::Pixel previous{at.x + around[(found + 7) % 8].x, at.y + around[(found + 7) % 8].y};
    backtrack = direction_of(next, previous);
    at = next;
    border.push_back(at);
  }
  if (border.size() > 1 && border.back() == start) border.pop_back();
  return border;
}

}  // namespace weft::folding
