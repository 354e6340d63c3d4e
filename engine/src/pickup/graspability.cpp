// The virtual-gripper graspability of seed 002 §III-B (see the header).
#include "weft/engine/pickup/graspability.hpp"

#include <algorithm>
#include <cmath>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

float height_at(ConstImageView<float> height, int x, int y) {
  x = std::clamp(x, 0, height.width - 1);
  y = std::clamp(y, 0, height.height - 1);
  const float h = height.at(x, y);
  return std::isnan(h) ? 0.0f : h;
}

// The gripper's frame at a ridge point: `across` along the normal, `along` the fold, both in pixels.
struct Frame {
  float x, y, nx, ny;
  float at_x(float across, float along) const { return x + across * nx - along * ny; }
  float at_y(float across, float along) const { return y + across * ny + along * nx; }
};

float sample(ConstImageView<float> height, const Frame& f, float across, float along) {
  return height_at(height, static_cast<int>(std::lround(f.at_x(across, along))),
                   static_cast<int>(std::lround(f.at_y(across, along))));
}

// Crests of the height profile across the opening (along the fold's centre line) that stand at least
// min_rise above the contact and are separated by a dip of that much.
int crests_across(ConstImageView<float> height, const Frame& f, int half_opening_px, float contact, float min_rise) {
  int crests = 0;
  bool in_crest = false;
  float peak = contact;
  for (int a = -half_opening_px; a <= half_opening_px; ++a) {
    const float h = sample(height, f, static_cast<float>(a), 0.0f);
    if (!in_crest && h >= contact + min_rise) {
      in_crest = true;
      peak = h;
      ++crests;
    } else if (in_crest) {
      peak = std::max(peak, h);
      if (h <= peak - min_rise && h < contact + min_rise) in_crest = false;
    }
  }
  return crests;
}

}  // namespace

GripperPlacement place_gripper(ConstImageView<float> height, const ridge::RidgePoint& point,
                               const GraspabilityParams& params) {
  const float px = 1.0f / params.metres_per_pixel;
  const int half_opening = std::max(1, static_cast<int>(std::lround(0.5f * params.gripper.opening_m * px)));
  const int half_width = std::max(0, static_cast<int>(std::lround(0.5f * params.gripper.jaw_width_m * px)));
  const Frame f{static_cast<float>(point.x) + point.offset_x, static_cast<float>(point.y) + point.offset_y,
                point.normal_x, point.normal_y};

  // Lowered until it touches: the highest surface point under either jaw (a line of jaw_width at ±opening/2).
  float contact = -INFINITY;
  for (int side : {-1, 1}) {
    for (int b = -half_width; b <= half_width; ++b) {
      contact = std::max(contact, sample(height, f, static_cast<float>(side * half_opening), static_cast<float>(b)));
    }
  }
  // Cloth between the jaws above the contact, up to the jaw depth; each sample is one pixel's area.
  double volume = 0;
  const double pixel_area = static_cast<double>(params.metres_per_pixel) * params.metres_per_pixel;
  for (int a = -half_opening + 1; a <= half_opening - 1; ++a) {
    for (int b = -half_width; b <= half_width; ++b) {
      const float h = sample(height, f, static_cast<float>(a), static_cast<float>(b));
      volume += std::clamp(h - contact, 0.0f, params.gripper.jaw_depth_m) * pixel_area;
    }
  }
  GripperPlacement placement;
  placement.candidate = {point, height_at(height, point.x, point.y), contact, static_cast<float>(volume)};
  placement.single_fold = crests_across(height, f, half_opening - 1, contact, params.min_fold_height_m) <= 1;
  return placement;
}

std::vector<GraspCandidate> rank_by_graspability(ConstImageView<float> height,
                                                 const std::vector<ridge::RidgePoint>& points,
                                                 const GraspabilityParams& params) {
  require(params.gripper.opening_m > 0 && params.gripper.jaw_width_m >= 0 && params.gripper.jaw_depth_m > 0 &&
              params.metres_per_pixel > 0 && params.min_volume_m3 >= 0 && params.min_fold_height_m > 0,
          ErrorCode::invalid_argument, "graspability needs a positive gripper, pixel size and fold height");
  require(!height.empty(), ErrorCode::invalid_argument, "graspability of an empty height map");
  std::vector<GraspCandidate> kept;
  for (const ridge::RidgePoint& p : points) {
    const GripperPlacement g = place_gripper(height, p, params);
    if (g.single_fold && g.candidate.volume_m3 >= params.min_volume_m3) kept.push_back(g.candidate);
  }
  std::stable_sort(kept.begin(), kept.end(),
                   [](const GraspCandidate& a, const GraspCandidate& b) { return a.volume_m3 > b.volume_m3; });
  return kept;
}

}  // namespace weft::engine
