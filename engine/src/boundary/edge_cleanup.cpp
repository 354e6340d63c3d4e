// Pinhole filling in edge images (see edge_cleanup.hpp): one flood fill per background component.
#include "weft/engine/boundary/edge_cleanup.hpp"

#include <array>
#include <vector>

#include "weft/core/error.hpp"

namespace weft::contour {

int fill_small_holes(ImageView<std::uint8_t> edges, int max_area_px, std::uint8_t fill_value) {
  require(!edges.empty() && edges.planes == 1 && max_area_px >= 0, ErrorCode::invalid_argument,
          "hole filling of a " + describe_size(edges) + " image up to " + std::to_string(max_area_px) + " px");
  const int w = edges.width, h = edges.height;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(w) * h, 0);
  std::vector<int> component, stack;
  constexpr std::array<int, 4> dx{1, -1, 0, 0}, dy{0, 0, 1, -1};
  int filled = 0;
  for (int start = 0; start < w * h; ++start) {
    if (seen[static_cast<std::size_t>(start)] || edges.at(start % w, start / w) != 0) continue;
    component.clear();
    stack.assign(1, start);
    seen[static_cast<std::size_t>(start)] = 1;
    bool touches_border = false;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      component.push_back(i);
      const int x = i % w, y = i / w;
      touches_border |= x == 0 || y == 0 || x == w - 1 || y == h - 1;
      for (int k = 0; k < 4; ++k) {
        const int nx = x + dx[k], ny = y + dy[k];
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const int j = ny * w + nx;
        if (seen[static_cast<std::size_t>(j)] || edges.at(nx, ny) != 0) continue;
        seen[static_cast<std::size_t>(j)] = 1;
        stack.push_back(j);
      }
    }
    if (touches_border || static_cast<int>(component.size()) > max_area_px) continue;
    for (int i : component) edges.at(i % w, i / w) = fill_value;
    filled += static_cast<int>(component.size());
  }
  return filled;
}

}  // namespace weft::contour
