// Seeded random height maps for the ridge-filter cross-check and tests: Gaussian folds, steps, noise,
// constants, extreme magnitudes and NaN holes, and single synthetic folds of known crest, width and direction.
#pragma once

#include <string>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/harness/check/random_cases.hpp"

namespace weft::harness {

struct HeightCase {
  Image<float> storage;  // may be wider than the view: the padding columns hold garbage to ignore
  ConstImageView<float> view;
  std::vector<float> sigmas;
  int pyramid_levels = 0;
  std::string description;
};

// A random height map of about `size` (large sizes are scaled down so the reference stays quick) with 1 to
// 4 random scales and 0 to ridge::max_pyramid_levels pyramid levels, drawn from `random`.
HeightCase random_height_case(CaseRandom& random, CaseSize size);

// A straight fold: height = amplitude·exp(−d²/(2·half_width²)) with d the signed distance (px) from the crest
// line through (crest_x, crest_y) at direction_deg (the fold runs along (cos, sin) of it), plus uniform noise
// of ±noise, seeded.
struct Fold {
  double crest_x = 0;
  double crest_y = 0;
  double direction_deg = 0;
  double half_width_px = 4;
  double amplitude = 0.03;
};
void add_fold(ImageView<float> height, const Fold& fold);
void add_noise(ImageView<float> height, double noise, std::uint64_t seed);

// Signed distance (px) from (x, y) to the fold's crest line.
double crest_distance(const Fold& fold, double x, double y);

}  // namespace weft::harness
