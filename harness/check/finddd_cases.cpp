// Synthetic normal fields for FINDDD: analytic surfaces, random orientations, NaN holes and odd sizes.
#include "weft/harness/check/finddd_cases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace weft::harness {
namespace {

void set_normal(Image<float>& image, int x, int y, double nx, double ny, double nz) {
  const double norm = std::sqrt(nx * nx + ny * ny + nz * nz);
  image.at(x, y, 0) = static_cast<float>(nx / norm);
  image.at(x, y, 1) = static_cast<float>(ny / norm);
  image.at(x, y, 2) = static_cast<float>(nz / norm);
}

// Unit normals drawn over the whole sphere but mostly facing the camera; a few lie past the equator.
Image<float> random_normals(int width, int height, CaseRandom& random) {
  Image<float> image(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double z = -random.uniform(-0.15, 1.0);
      const double phi = random.uniform(0.0, 2 * std::numbers::pi);
      const double r = std::sqrt(std::max(0.0, 1 - z * z));
      set_normal(image, x, y, r * std::cos(phi), r * std::sin(phi), z);
    }
  }
  return image;
}

// Isolated bad pixels: NaN in one or all planes, or an infinite component.
void sprinkle_bad_pixels(Image<float>& image, CaseRandom& random, double fraction) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (!random.chance(fraction)) continue;
      const int kind = static_cast<int>(random.integer(0, 2));
      if (kind == 0) {
        for (int p = 0; p < 3; ++p) image.at(x, y, p) = nan;
      } else {
        image.at(x, y, static_cast<int>(random.integer(0, 2))) = kind == 1 ? nan : inf;
      }
    }
  }
}

Image<float> random_field(int width, int height, CaseRandom& random, int style, std::string& what) {
  switch (style) {
    case 0: {
      const float nx = static_cast<float>(random.uniform(-0.6, 0.6)),
                  ny = static_cast<float>(random.uniform(-0.6, 0.6));
      what = "plane";
      return constant_normals(width, height, nx, ny, -1.0f);
    }
    case 1:
      what = "sphere";
      return sphere_normals(width, height, random.uniform(0, width), random.uniform(0, height),
                            random.uniform(3, 1.0 + std::max(width, height)));
    case 2:
      what = "wrinkles";
      return wrinkled_normals(width, height, random.uniform(0.5, 6), random.uniform(4, 40),
                              random.uniform(0, std::numbers::pi));
    default: what = "random"; return random_normals(width, height, random);
  }
}

}  // namespace

Image<float> constant_normals(int width, int height, float nx, float ny, float nz) {
  Image<float> image(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) set_normal(image, x, y, nx, ny, nz);
  }
  return image;
}

Image<float> wrinkled_normals(int width, int height, double amplitude_px, double period_px, double angle_rad) {
  Image<float> image(width, height, 3);
  const double k = 2 * std::numbers::pi / period_px;
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double slope = amplitude_px * k * std::cos(k * (x * c + y * s));
      set_normal(image, x, y, slope * c, slope * s, -1.0);
    }
  }
  return image;
}

Image<float> sphere_normals(int width, int height, double cx, double cy, double radius_px) {
  Image<float> image(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double dx = x - cx, dy = y - cy, rho2 = dx * dx + dy * dy;
      if (rho2 < radius_px * radius_px)
        set_normal(image, x, y, dx, dy, -std::sqrt(radius_px * radius_px - rho2));
      else
        set_normal(image, x, y, 0, 0, -1);
    }
  }
  return image;
}

void punch_nan_holes(Image<float>& normals, CaseRandom& random, int count, int max_radius_px) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int h = 0; h < count; ++h) {
    const int cx = static_cast<int>(random.integer(0, normals.width() - 1));
    const int cy = static_cast<int>(random.integer(0, normals.height() - 1));
    const int r = static_cast<int>(random.integer(0, max_radius_px));
    for (int y = std::max(0, cy - r); y <= std::min(normals.height() - 1, cy + r); ++y) {
      for (int x = std::max(0, cx - r); x <= std::min(normals.width() - 1, cx + r); ++x) {
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > r * r) continue;
        for (int p = 0; p < 3; ++p) normals.at(x, y, p) = nan;
      }
    }
  }
}

// Small frames (the reference costs 16·o box sums a pixel): a support square of 4–31 px, frames up to 40 px
// larger, a few smaller than the square or entirely NaN, which every backend must refuse alike.
FindddCase random_finddd_case(CaseRandom& random, int index) {
  FindddCase c;
  const std::vector<int> counts = finddd::supported_bin_counts();
  c.params.orientation_bins =
      random.chance(0.7) ? (random.chance(0.6) ? 13 : 41) : counts[static_cast<std::size_t>(random.integer(0, 5))];
  c.params.cells_per_side = random.chance(0.6) ? 4 : static_cast<int>(random.integer(1, 5));
  c.params.support_side = static_cast<int>(random.integer(c.params.cells_per_side, 31));
  c.params.soft_voting = random.chance(0.75);
  const int s = c.params.support_side;
  const int grow = c.params.orientation_bins > 41 ? 16 : 40;
  int width = s + static_cast<int>(random.integer(0, grow)), height = s + static_cast<int>(random.integer(0, grow));
  const bool too_small = index % 23 == 5;
  if (too_small) (random.chance(0.5) ? width : height) = s - 1;
  std::string what;
  c.normals =
      random_field(std::max(1, width), std::max(1, height), random, static_cast<int>(random.integer(0, 3)), what);
  if (random.chance(0.6)) punch_nan_holes(c.normals, random, static_cast<int>(random.integer(1, 6)), s);
  if (random.chance(0.5)) sprinkle_bad_pixels(c.normals, random, random.uniform(0.0, 0.2));
  if (index % 29 == 7) {
    what += " all-NaN";
    std::fill(c.normals.data(), c.normals.data() + c.normals.width() * c.normals.height() * 3,
              std::numeric_limits<float>::quiet_NaN());
  }
  c.description = std::to_string(width) + "x" + std::to_string(height) + " " + what +
                  " o=" + std::to_string(c.params.orientation_bins) + " s=" + std::to_string(s) +
                  " g=" + std::to_string(c.params.cells_per_side) + (c.params.soft_voting ? " soft" : " hard");
  return c;
}

}  // namespace weft::harness
