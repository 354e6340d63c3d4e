// Seeded random binary images for Zhang-Suen thinning: noise, filled blobs, lines, text-like strokes, and
// the degenerate all-background and all-foreground images, shared by `weft check` and the tests.
#pragma once

#include <cstdint>
#include <string>

#include "weft/core/image.hpp"
#include "weft/harness/check/random_cases.hpp"

namespace weft::harness {

struct BinaryCase {
  Image<std::uint8_t> storage;  // may be wider than the view: the padding columns hold garbage to ignore
  ConstImageView<std::uint8_t> view;
  std::string description;
};

// A random image of `size`: its kind, foreground values (255, or any non-zero byte) and padding are drawn
// from `random`. Thick shapes are kept to sizes whose reference thinning stays quick (about a million
// pixel-iterations), so hundreds of cases run in seconds.
BinaryCase random_binary_case(CaseRandom& random, CaseSize size);

// A filled disc and a stroke of `thickness` pixels from (x0, y0) to (x1, y1), drawn with `value`.
void fill_disc(ImageView<std::uint8_t> image, double cx, double cy, double radius, std::uint8_t value);
void draw_stroke(ImageView<std::uint8_t> image, double x0, double y0, double x1, double y1, double thickness,
                 std::uint8_t value);

}  // namespace weft::harness
