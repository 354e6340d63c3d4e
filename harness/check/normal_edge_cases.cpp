// Depth sequences for the normal-based edge checks. A surface is drawn once, then every frame adds its own
// noise, so the temporal mean has something to smooth; holes and extreme values are per frame too.
#include "weft/harness/check/normal_edge_cases.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace weft::harness {
namespace {

struct Surface {
  int kind;  // 0 tilted plane, 1 waves, 2 a step, 3 a box on a plane
  double distance, tilt_u, tilt_v, wave, step_angle, step_m;
};

double depth_at(const Surface& s, int u, int v, int w, int h) {
  double z = s.distance + s.tilt_u * u + s.tilt_v * v;
  if (s.kind == 1) z += s.wave * std::sin(u * 0.21) * std::cos(v * 0.17);
  const double side = (u - w / 2.0) * std::cos(s.step_angle) + (v - h / 2.0) * std::sin(s.step_angle);
  if (s.kind == 2 && side > 0) z -= s.step_m;
  if (s.kind == 3 && std::abs(u - w / 2.0) < w / 4.0 && std::abs(v - h / 2.0) < h / 4.0) z -= s.step_m;
  return z;
}

// A hole or an extreme reading: every kind of depth the spec calls invalid, and valid ones far off scale.
float odd_depth(CaseRandom& random) {
  constexpr float values[] = {std::numeric_limits<float>::quiet_NaN(),
                              0.0f,
                              -1.0f,
                              std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(),
                              std::numeric_limits<float>::max(),
                              1e-30f,
                              1e4f,
                              1e-3f};
  return values[random.integer(0, 8)];
}

}  // namespace

NormalEdgeCase random_normal_edge_case(CaseRandom& random, int index) {
  const CaseSize size = case_size(random, index);
  const int w = size.width, h = size.height;
  const int frames = static_cast<int>(random.integer(1, 5));
  NormalEdgeCase c{Image<float>(w, h, frames), {}, {}, {}};
  c.camera.fx = random.uniform(50, 1000);
  c.camera.fy = c.camera.fx * random.uniform(0.9, 1.1);
  c.camera.cx = random.uniform(0, w);
  c.camera.cy = random.uniform(0, h);
  c.camera.width = w;
  c.camera.height = h;
  c.params.spatial_radius = static_cast<int>(random.integer(0, 3));
  // Mostly near the useful range; sometimes at ±1 and 0, where many pixels tie or all are edges.
  const double t = random.unit();
  c.params.threshold = t < 0.1    ? 1.0f
                       : t < 0.15 ? -1.0f
                       : t < 0.2  ? 0.0f
                                  : static_cast<float>(random.uniform(0.5, 0.9999));
  const Surface s{static_cast<int>(random.integer(0, 3)),
                  random.uniform(0.3, 5.0),
                  random.uniform(-2, 2) / w,
                  random.uniform(-2, 2) / h,
                  random.uniform(0, 0.2),
                  random.uniform(0, std::numbers::pi),
                  random.uniform(0.05, 1.0)};
  const double sigma = random.chance(0.3) ? 0.0 : random.uniform(0.0005, 0.01);
  const double odd_rate = random.chance(0.5) ? 0.0 : random.uniform(0.0, 0.1);
  for (int i = 0; i < frames; ++i)
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const double noise = sigma * (random.unit() + random.unit() - 1.0);
        c.frames.at(u, v, i) =
            random.chance(odd_rate) ? odd_depth(random) : static_cast<float>(depth_at(s, u, v, w, h) + noise);
      }
  c.description = std::to_string(w) + "x" + std::to_string(h) + ", " + std::to_string(frames) + " frames, surface " +
                  std::to_string(s.kind) + ", r " + std::to_string(c.params.spatial_radius) + ", threshold " +
                  std::to_string(c.params.threshold) + ", odd depths " + std::to_string(odd_rate);
  return c;
}

}  // namespace weft::harness
