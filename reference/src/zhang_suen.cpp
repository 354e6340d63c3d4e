// Reference Zhang-Suen thinning: the conditions of Zhang & Suen 1984 evaluated pixel by pixel, literally.
// The image is copied into a frame one pixel wider on every side whose frame stays 0: that frame is the
// "outside is background" border rule of the spec (kernels/include/weft/kernels/zhang_suen.hpp).
#include "weft/reference/zhang_suen.hpp"

#include <array>
#include <utility>
#include <vector>

namespace weft::reference {
namespace {

class FramedImage {
 public:
  explicit FramedImage(ConstImageView<std::uint8_t> binary)
      : width_(binary.width + 2), pixels_(static_cast<std::size_t>(width_) * (binary.height + 2), 0) {
    for (int y = 0; y < binary.height; ++y) {
      for (int x = 0; x < binary.width; ++x) at(x, y) = binary.at(x, y) != 0 ? 1 : 0;
    }
  }
  // (x, y) in image coordinates; -1 and width/height address the frame.
  std::uint8_t& at(int x, int y) { return pixels_[static_cast<std::size_t>(y + 1) * width_ + (x + 1)]; }

 private:
  int width_;
  std::vector<std::uint8_t> pixels_;
};

// P2 … P9 of P1 = (x, y), in the paper's order: north, then clockwise.
std::array<int, 8> neighbours(FramedImage& image, int x, int y) {
  return {image.at(x, y - 1), image.at(x + 1, y - 1), image.at(x + 1, y), image.at(x + 1, y + 1),
          image.at(x, y + 1), image.at(x - 1, y + 1), image.at(x - 1, y), image.at(x - 1, y - 1)};
}

// Zhang & Suen 1984, conditions (a)–(d) of the first sub-iteration and (c')–(d') of the second.
bool deletable(const std::array<int, 8>& p, bool second_subiteration) {
  const int p2 = p[0], p4 = p[2], p6 = p[4], p8 = p[6];
  int b = 0;
  int a = 0;
  for (int i = 0; i < 8; ++i) {
    b += p[i];
    a += (p[i] == 0 && p[(i + 1) % 8] == 1) ? 1 : 0;
  }
  if (b < 2 || b > 6 || a != 1) return false;
  if (!second_subiteration) return p2 * p4 * p6 == 0 && p4 * p6 * p8 == 0;
  return p2 * p4 * p8 == 0 && p2 * p6 * p8 == 0;
}

// One parallel sub-iteration: every decision reads the state before any deletion. Returns whether any
// pixel was deleted.
bool subiteration(FramedImage& image, int width, int height, bool second_subiteration) {
  std::vector<std::pair<int, int>> deleted;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (image.at(x, y) != 0 && deletable(neighbours(image, x, y), second_subiteration)) deleted.emplace_back(x, y);
    }
  }
  for (const auto& [x, y] : deleted) image.at(x, y) = 0;
  return !deleted.empty();
}

}  // namespace

int zhang_suen(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton) {
  FramedImage image(binary);
  int iterations = 0;
  while (true) {
    const bool first_deleted = subiteration(image, binary.width, binary.height, false);
    const bool second_deleted = subiteration(image, binary.width, binary.height, true);
    if (!first_deleted && !second_deleted) break;
    ++iterations;
  }
  for (int y = 0; y < binary.height; ++y) {
    for (int x = 0; x < binary.width; ++x) skeleton.at(x, y) = image.at(x, y) != 0 ? zhang_suen_skeleton_value : 0;
  }
  return iterations;
}

}  // namespace weft::reference
