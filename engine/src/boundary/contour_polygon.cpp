// Curvature-based corners of a closed contour and their lifting to 3D (seed 004, §IV-C).
#include "weft/engine/boundary/contour_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace weft::contour {
namespace {

const Pixel& at(const std::vector<Pixel>& c, int i) {
  const int n = static_cast<int>(c.size());
  return c[static_cast<std::size_t>(((i % n) + n) % n)];
}

// The turning angle at i in degrees: 0 on a straight run, 180 at a spike.
double turn_deg(const std::vector<Pixel>& c, int i, int k) {
  const Pixel a = at(c, i - k), p = at(c, i), b = at(c, i + k);
  const double ux = p.x - a.x, uy = p.y - a.y, vx = b.x - p.x, vy = b.y - p.y;
  const double nu = std::hypot(ux, uy), nv = std::hypot(vx, vy);
  if (nu == 0 || nv == 0) return 0;
  return std::acos(std::clamp((ux * vx + uy * vy) / (nu * nv), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

double distance_to_chord(Pixel p, Pixel a, Pixel b) {
  const double dx = b.x - a.x, dy = b.y - a.y, length = std::hypot(dx, dy);
  if (length == 0) return std::hypot(p.x - a.x, p.y - a.y);
  return std::abs(dx * (p.y - a.y) - dy * (p.x - a.x)) / length;
}

// Douglas–Peucker between corners a and b (contour indices, b after a going round, b ≤ a + n).
void refine(const std::vector<Pixel>& c, int a, int b, double max_deviation, std::vector<int>& out) {
  int worst = -1;
  double worst_distance = max_deviation;
  for (int i = a + 1; i < b; ++i) {
    const double d = distance_to_chord(at(c, i), at(c, a), at(c, b));
    if (d > worst_distance) worst_distance = d, worst = i;
  }
  if (worst < 0) return;
  refine(c, a, worst, max_deviation, out);
  out.push_back(worst % static_cast<int>(c.size()));
  refine(c, worst, b, max_deviation, out);
}

std::vector<int> curvature_maxima(const std::vector<Pixel>& c, const CornerParams& params) {
  const int n = static_cast<int>(c.size());
  const int k = std::max(1, std::min(params.k, (n - 1) / 2));
  std::vector<double> turn(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) turn[static_cast<std::size_t>(i)] = turn_deg(c, i, k);
  std::vector<int> corners;
  for (int i = 0; i < n; ++i) {
    const double t = turn[static_cast<std::size_t>(i)];
    if (t < params.min_turn_deg) continue;
    bool maximum = true;  // strictly above the earlier neighbours, at least the later ones: one per plateau
    for (int d = 1; d <= k && maximum; ++d)
      maximum =
          t > turn[static_cast<std::size_t>(((i - d) % n + n) % n)] && t >= turn[static_cast<std::size_t>((i + d) % n)];
    if (maximum) corners.push_back(i);
  }
  return corners;
}

}  // namespace

std::vector<int> polygon_corners(const std::vector<Pixel>& contour, const CornerParams& params) {
  const int n = static_cast<int>(contour.size());
  if (n < 3) {
    std::vector<int> all(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
    return all;
  }
  std::vector<int> seeds = curvature_maxima(contour, params);
  if (seeds.empty()) seeds = {0};
  if (seeds.size() == 1) {  // a smooth loop: split it in two halves
    seeds.push_back((seeds[0] + n / 2) % n);
    std::sort(seeds.begin(), seeds.end());
  }
  std::vector<int> corners;
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    const int a = seeds[s];
    const int b = s + 1 < seeds.size() ? seeds[s + 1] : seeds[0] + n;
    corners.push_back(a);
    refine(contour, a, b, params.max_deviation_px, corners);
  }
  if (corners.size() < 3) {  // two corners on a straight contour: add the farthest point anyway
    refine(contour, corners[0], corners[1], 0.0, corners);
    std::sort(corners.begin(), corners.end());
  }
  return corners;
}

std::vector<Eigen::Vector3d> lift_to_3d(ConstImageView<float> depth, const CameraIntrinsics& camera,
                                        const std::vector<Pixel>& pixels, int search_radius_px) {
  std::vector<Eigen::Vector3d> points;
  for (const Pixel& p : pixels) {
    float nearest = INFINITY;
    for (int y = std::max(0, p.y - search_radius_px); y <= std::min(depth.height - 1, p.y + search_radius_px); ++y)
      for (int x = std::max(0, p.x - search_radius_px); x <= std::min(depth.width - 1, p.x + search_radius_px); ++x) {
        const float z = depth.at(x, y);
        if (z > 0.0f && z < nearest) nearest = z;
      }
    if (!std::isfinite(nearest)) continue;
    const double z = nearest;
    points.emplace_back((p.x - camera.cx) / camera.fx * z, (p.y - camera.cy) / camera.fy * z, z);
  }
  return points;
}

}  // namespace weft::contour
