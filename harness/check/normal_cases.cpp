// Synthetic clouds for the normals checks: pinhole views of smooth, wrinkled and stepped surfaces.
#include "weft/harness/check/normal_cases.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace weft::harness {
namespace {

constexpr double nan_d = std::numeric_limits<double>::quiet_NaN();

CameraIntrinsics scaled_kinect(int width, int height) {
  CameraIntrinsics camera;
  const double scale = std::max(width / 640.0, height / 480.0);
  camera.fx = camera.fy = 525.0 * std::max(scale, 0.05);
  camera.cx = (width - 1) / 2.0;
  camera.cy = (height - 1) / 2.0;
  camera.width = width;
  camera.height = height;
  return camera;
}

struct Ridge {
  double u0, v0, angle, width_px, height_m;
};

std::vector<Ridge> random_ridges(CaseRandom& random, int count, int width, int height) {
  std::vector<Ridge> ridges;
  for (int i = 0; i < count; ++i) {
    ridges.push_back({random.uniform(0, width), random.uniform(0, height), random.uniform(0, std::numbers::pi),
                      random.uniform(3, 12 + 0.05 * width), random.uniform(-0.03, 0.03)});
  }
  return ridges;
}

double ridge_height(const std::vector<Ridge>& ridges, double u, double v) {
  double z = 0.0;
  for (const Ridge& r : ridges) {
    const double across = (u - r.u0) * std::sin(r.angle) - (v - r.v0) * std::cos(r.angle);
    z += r.height_m * std::exp(-across * across / (2.0 * r.width_px * r.width_px));
  }
  return z;
}

// A zero-mean noise with roughly Gaussian shape (sum of four uniforms), deterministic per seed.
double noise(CaseRandom& random, double sigma) {
  if (sigma == 0.0) return 0.0;
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += random.uniform(-1.0, 1.0);
  return sigma * s * 0.866;
}

// The awkward sizes first, then mostly small odd ones and a few as large as a VGA frame.
CaseSize normal_case_size(CaseRandom& random, int index) {
  static constexpr std::array<CaseSize, 9> awkward{
      {{1, 1}, {1, 17}, {17, 1}, {3, 3}, {4, 4}, {7, 3}, {31, 33}, {67, 5}, {161, 121}}};
  if (index < static_cast<int>(awkward.size())) return awkward[index];
  const double pick = random.unit();
  if (pick < 0.80) return {static_cast<int>(random.integer(2, 90)), static_cast<int>(random.integer(2, 90))};
  if (pick < 0.97) return {static_cast<int>(random.integer(91, 260)), static_cast<int>(random.integer(40, 200))};
  return {static_cast<int>(random.integer(300, 641)), static_cast<int>(random.integer(200, 481))};
}

void punch_holes(CaseRandom& random, OrganizedCloud& cloud, int discs, double dropout) {
  const float nan_f = std::numeric_limits<float>::quiet_NaN();
  const auto drop = [&](int u, int v) { cloud.x.at(u, v) = cloud.y.at(u, v) = cloud.z.at(u, v) = nan_f; };
  for (int i = 0; i < discs; ++i) {
    const double cu = random.uniform(0, cloud.width());
    const double cv = random.uniform(0, cloud.height());
    const double radius = random.uniform(0.5, 2.0 + 0.08 * std::min(cloud.width(), cloud.height()));
    for (int v = 0; v < cloud.height(); ++v) {
      for (int u = 0; u < cloud.width(); ++u) {
        if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= radius * radius) drop(u, v);
      }
    }
  }
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) {
      if (random.chance(dropout)) drop(u, v);
    }
  }
}

}  // namespace

OrganizedCloud wrinkled_cloth(int width, int height, std::uint64_t seed, double distance_m) {
  CaseRandom random(seed);
  const std::vector<Ridge> ridges = random_ridges(random, 12, width, height);
  const double tilt_u = random.uniform(-0.3, 0.3) / width;
  const double tilt_v = random.uniform(0.1, 0.4) / height;
  return cloud_from_depth(width, height, scaled_kinect(width, height), [&](int u, int v) {
    const double wrinkle = 0.002 * std::sin(0.9 * u + 0.4 * v) * std::sin(0.3 * v);
    return distance_m + tilt_u * u + tilt_v * v + ridge_height(ridges, u, v) + wrinkle;
  });
}

NormalCase random_normal_case(CaseRandom& random, int index) {
  const CaseSize size = normal_case_size(random, index);
  const int w = size.width;
  const int h = size.height;
  const int surface = static_cast<int>(random.integer(0, 3));
  const double distance = random.uniform(0.5, 4.0);
  const double sigma = random.chance(0.5) ? 0.0 : random.uniform(0.0002, 0.003) * distance * distance;
  const std::vector<Ridge> ridges = random_ridges(random, static_cast<int>(random.integer(1, 8)), w, h);
  const double tilt_u = random.uniform(-1.0, 1.0) / std::max(w, 1);
  const double tilt_v = random.uniform(-1.0, 1.0) / std::max(h, 1);
  const double step_angle = random.uniform(0, std::numbers::pi);
  const double step_m = random.uniform(0.1, 1.0);
  CaseRandom noise_random(random.bits());
  const auto depth = [&](int u, int v) -> double {
    double z = distance + tilt_u * u + tilt_v * v;
    if (surface == 1) z += ridge_height(ridges, u, v);
    if (surface == 2) z += 0.2 * std::sin(u * 0.15) * std::cos(v * 0.11);
    if (surface == 3) {
      const double side = (u - w / 2.0) * std::cos(step_angle) + (v - h / 2.0) * std::sin(step_angle);
      z += side > 0 ? step_m : 0.0;
      z += ridge_height(ridges, u, v);
    }
    z += noise(noise_random, sigma);
    return z > 0.05 ? z : nan_d;
  };
  NormalCase c;
  c.cloud = cloud_from_depth(w, h, scaled_kinect(w, h), depth);
  const int discs = random.chance(0.6) ? static_cast<int>(random.integer(1, 6)) : 0;
  const double dropout = random.chance(0.3) ? random.uniform(0.0, 0.03) : 0.0;
  punch_holes(random, c.cloud, discs, dropout);
  if (random.chance(0.05)) punch_holes(random, c.cloud, 0, 1.0);  // no valid point at all

  const double scale_pick = random.unit();
  const float scale = scale_pick < 0.05 ? 1e-3f : scale_pick < 0.10 ? 1e3f : 1.0f;  // millimetre or km units
  if (scale != 1.0f) {
    for (Image<float>* plane : {&c.cloud.x, &c.cloud.y, &c.cloud.z}) {
      for (std::size_t i = 0; i < c.cloud.size(); ++i) plane->data()[i] *= scale;
    }
  }
  c.params.method = random.chance(0.5) ? normals::Method::covariance : normals::Method::average_3d_gradient;
  c.params.normal_smoothing_size = static_cast<float>(random.chance(0.3) ? 10.0 : random.uniform(2.1, 24.0));
  const std::array<float, 4> factors{0.005f, 0.02f, 0.02f, 0.1f};
  c.params.max_depth_change_factor = factors[static_cast<std::size_t>(random.integer(0, 3))];
  c.params.depth_dependent_smoothing = random.chance(0.25);

  c.description = std::to_string(w) + "x" + std::to_string(h) + " surface " + std::to_string(surface) + " z " +
                  std::to_string(distance) + " noise " + std::to_string(sigma) + " holes " + std::to_string(discs) +
                  " dropout " + std::to_string(dropout) + " units×" + std::to_string(scale) + " " +
                  (c.params.method == normals::Method::covariance ? "covariance" : "average_3d_gradient") +
                  " smoothing " + std::to_string(c.params.normal_smoothing_size) + " factor " +
                  std::to_string(c.params.max_depth_change_factor) +
                  (c.params.depth_dependent_smoothing ? " depth-dependent" : "");
  return c;
}

}  // namespace weft::harness
