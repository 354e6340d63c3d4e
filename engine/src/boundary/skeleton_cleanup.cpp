// Staircase corners of a skeleton (see skeleton_cleanup.hpp).
#include "weft/engine/boundary/skeleton_cleanup.hpp"

#include <array>

#include "weft/core/error.hpp"

namespace weft::contour {
namespace {

// The four 4-neighbours clockwise from north; corner k lies between side k and side k+1.
constexpr std::array<int, 4> side_x{0, 1, 0, -1};
constexpr std::array<int, 4> side_y{-1, 0, 1, 0};

bool on(ImageView<std::uint8_t> s, int x, int y) {
  return x >= 0 && y >= 0 && x < s.width && y < s.height && s.at(x, y) != 0;
}

// Sides k and k+1 set; the two other sides and the corner between them clear.
bool staircase_corner(ImageView<std::uint8_t> s, int x, int y) {
  for (int k = 0; k < 4; ++k) {
    const int a = k, b = (k + 1) % 4, c = (k + 2) % 4, d = (k + 3) % 4;
    const bool set = on(s, x + side_x[a], y + side_y[a]) && on(s, x + side_x[b], y + side_y[b]);
    const bool clear = !on(s, x + side_x[c], y + side_y[c]) && !on(s, x + side_x[d], y + side_y[d]) &&
                       !on(s, x + side_x[c] + side_x[d], y + side_y[c] + side_y[d]);
    if (set && clear) return true;
  }
  return false;
}

}  // namespace

int remove_staircase_corners(ImageView<std::uint8_t> skeleton) {
  require(!skeleton.empty() && skeleton.planes == 1, ErrorCode::invalid_argument,
          "staircase cleanup of a " + describe_size(skeleton) + " image (needs one non-empty plane)");
  int deleted = 0;
  for (int y = 0; y < skeleton.height; ++y)
    for (int x = 0; x < skeleton.width; ++x) {
      if (skeleton.at(x, y) == 0 || !staircase_corner(skeleton, x, y)) continue;
      skeleton.at(x, y) = 0;
      ++deleted;
    }
  return deleted;
}

}  // namespace weft::contour
