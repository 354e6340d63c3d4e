// Crests of settled cloth from its mesh: cross-sections over rods, ray-cast profiles across pile folds.
#include "mesh_crests.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>

namespace weft::testing_crests {
namespace {

// The contiguous run of samples around the one at `top` that lie within `depth` of it: first and last index.
std::pair<long, long> run_within(const std::vector<double>& h, long top, double depth) {
  const double level = h[static_cast<std::size_t>(top)] - depth;
  long lo = top, hi = top;
  while (lo > 0 && h[static_cast<std::size_t>(lo - 1)] >= level) --lo;
  while (hi + 1 < static_cast<long>(h.size()) && h[static_cast<std::size_t>(hi + 1)] >= level) ++hi;
  return {lo, hi};
}

// A sampled height profile's crest: the middle of the contiguous run of samples around the highest one
// that lie within cap_depth of it, as a fractional sample index; and the run within top_depth of it (the
// top's own stretch). Also reports how far the profile falls on each side of the top (for the prominence
// test of the pile probes).
struct ProfileCrest {
  double centre = 0;
  double top = 0;
  double fall_before = 0, fall_after = 0;
  long top_first = 0, top_last = 0;
};

ProfileCrest crest_of(const std::vector<double>& h, double cap_depth, double top_depth = 0) {
  const auto top_it = std::max_element(h.begin(), h.end());
  const long top = top_it - h.begin();
  const auto [lo, hi] = run_within(h, top, cap_depth);
  ProfileCrest c;
  std::tie(c.top_first, c.top_last) = run_within(h, top, top_depth);
  c.centre = 0.5 * static_cast<double>(lo + hi);
  c.top = *top_it;
  c.fall_before = *top_it - *std::min_element(h.begin(), top_it + 1);
  c.fall_after = *top_it - *std::min_element(top_it, h.end());
  return c;
}

// The upper envelope of the cloth in the vertical plane through `centre` across the rod (axis `along`,
// lateral `across`): heights at offsets −half_window … +half_window, `step` apart; −inf where no cloth.
std::vector<double> cross_section(const std::vector<TriangleMesh>& cloth, const Eigen::Vector3f& centre,
                                  const Eigen::Vector3f& along, const Eigen::Vector3f& across, float half_window,
                                  float step) {
  const int n = static_cast<int>(std::lround(2 * half_window / step)) + 1;
  std::vector<double> envelope(static_cast<std::size_t>(n), -std::numeric_limits<double>::infinity());
  for (const TriangleMesh& mesh : cloth) {
    for (const Eigen::Vector3i& t : mesh.triangles) {
      Eigen::Vector3f p[3];
      float d[3];
      for (int k = 0; k < 3; ++k)
        p[k] = mesh.vertices[static_cast<std::size_t>(t[k])], d[k] = (p[k] - centre).dot(along);
      // The plane cuts the triangle along a segment between the two edges whose ends it separates.
      Eigen::Vector2f ends[2];
      int found = 0;
      for (int k = 0; k < 3 && found < 2; ++k) {
        const int j = (k + 1) % 3;
        if ((d[k] < 0) == (d[j] < 0)) continue;
        const Eigen::Vector3f q = p[k] + (d[k] / (d[k] - d[j])) * (p[j] - p[k]);
        ends[found++] = Eigen::Vector2f((q - centre).dot(across), q.z());
      }
      if (found < 2) continue;
      if (ends[0].x() > ends[1].x()) std::swap(ends[0], ends[1]);
      const int first = std::max(0, static_cast<int>(std::ceil((ends[0].x() + half_window) / step)));
      const int last = std::min(n - 1, static_cast<int>(std::floor((ends[1].x() + half_window) / step)));
      for (int i = first; i <= last; ++i) {
        const float l = -half_window + step * static_cast<float>(i);
        const float span = ends[1].x() - ends[0].x();
        const float z = span > 0 ? ends[0].y() + (l - ends[0].x()) / span * (ends[1].y() - ends[0].y()) : ends[1].y();
        envelope[static_cast<std::size_t>(i)] = std::max(envelope[static_cast<std::size_t>(i)], static_cast<double>(z));
      }
    }
  }
  return envelope;
}

// The point of the segment a–b nearest to p.
Eigen::Vector2d nearest_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  return a + std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) * ab;
}

double line_angle_deg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double c = std::fabs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c)) * 180.0 / std::numbers::pi;
}

// Height above the table (z) of the first mesh surface seen through the fractional pixel, or NaN.
double height_seen(const hw_emul::RayCaster& meshes, const View& view, const Eigen::Vector2d& pixel) {
  const CameraIntrinsics& c = view.camera;
  const Eigen::Vector3f ray(static_cast<float>((pixel.x() - c.cx) / c.fx),
                            static_cast<float>((pixel.y() - c.cy) / c.fy), 1.0f);
  const Eigen::Vector3f origin = view.camera_to_world.translation();
  const Eigen::Vector3f direction = view.camera_to_world.linear() * ray;
  const hw_emul::RayHit hit = meshes.cast(origin, direction);
  return hit.found ? static_cast<double>((origin + hit.t * direction).z()) : std::numeric_limits<double>::quiet_NaN();
}

// Where the mesh profile's crest lies along the line (px along `normal` from `pixel`), and its top's own
// stretch (first, last); all NaN when there is no real crest.
struct LineCrest {
  double offset = std::numeric_limits<double>::quiet_NaN();
  double top_first = std::numeric_limits<double>::quiet_NaN(), top_last = top_first;
};

LineCrest probe_line(const hw_emul::RayCaster& meshes, const View& view, const Eigen::Vector2d& pixel,
                     const Eigen::Vector2d& normal, const ProbeParams& params) {
  const int n = static_cast<int>(std::lround(2 * params.half_length_px / params.step_px)) + 1;
  std::vector<double> h(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double s = -params.half_length_px + params.step_px * i;
    h[static_cast<std::size_t>(i)] = height_seen(meshes, view, pixel + s * normal);
    if (std::isnan(h[static_cast<std::size_t>(i)])) return {};
  }
  const ProfileCrest crest = crest_of(h, params.cap_depth_m, params.top_depth_m);
  const auto at = [&](double sample) { return -params.half_length_px + params.step_px * sample; };
  const double offset = at(crest.centre);
  const bool real = crest.fall_before >= params.min_prominence_m && crest.fall_after >= params.min_prominence_m;
  if (!real || std::fabs(offset) > 0.5 * params.half_length_px) return {};
  return {offset, at(static_cast<double>(crest.top_first)), at(static_cast<double>(crest.top_last))};
}

}  // namespace

Eigen::Vector2d project(const View& view, const Eigen::Vector3f& world) {
  const Eigen::Vector3f p = view.camera_to_world.inverse() * world;
  return {view.camera.cx + view.camera.fx * p.x() / p.z(), view.camera.cy + view.camera.fy * p.y() / p.z()};
}

std::vector<Eigen::Vector2d> rod_crest(const std::vector<TriangleMesh>& cloth, const hw_emul::Capsule& rod,
                                       const View& view, const RodCrestParams& params) {
  const Eigen::Vector3f along = (rod.b - rod.a).normalized();
  const Eigen::Vector3f across = Eigen::Vector3f::UnitZ().cross(along).normalized();
  const float length = (rod.b - rod.a).norm();
  constexpr float lateral_step_m = 0.00025f;
  std::vector<Eigen::Vector2d> crest;
  for (float s = params.end_margin_m; s <= length - params.end_margin_m; s += params.step_m) {
    const Eigen::Vector3f centre = rod.a + s * along;
    const std::vector<double> h = cross_section(cloth, centre, along, across, params.half_window_m, lateral_step_m);
    if (!std::isfinite(*std::max_element(h.begin(), h.end()))) continue;
    if (*std::max_element(h.begin(), h.end()) < centre.z() + rod.radius_m) continue;  // no cloth over the rod
    const ProfileCrest c = crest_of(h, params.cap_depth_m);
    const float l = -params.half_window_m + lateral_step_m * static_cast<float>(c.centre);
    const Eigen::Vector3f top(centre.x() + l * across.x(), centre.y() + l * across.y(), static_cast<float>(c.top));
    crest.push_back(project(view, top));
  }
  return crest;
}

CrestMatch match_to_crest(const std::vector<std::vector<Eigen::Vector2d>>& crests, const Eigen::Vector2d& pixel,
                          const Eigen::Vector2d& normal, double capture_px) {
  CrestMatch best;
  best.distance_px = capture_px;
  const Eigen::Vector2d fold(-normal.y(), normal.x());
  for (std::size_t c = 0; c < crests.size(); ++c) {
    const std::vector<Eigen::Vector2d>& line = crests[c];
    if (line.size() < 8) continue;
    // Beyond either end (along the crest's direction over its last samples) the pixel is not matched.
    const std::size_t n = line.size();
    if ((pixel - line[0]).dot(line[3] - line[0]) < 0 || (pixel - line[n - 1]).dot(line[n - 1] - line[n - 4]) > 0)
      continue;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Eigen::Vector2d foot = nearest_on_segment(pixel, line[i], line[i + 1]);
      const double d = (foot - pixel).norm();
      if (d > best.distance_px) continue;
      best.crest = static_cast<int>(c);
      best.distance_px = d;
      best.foot = foot;
      const std::size_t lo = i >= 3 ? i - 3 : 0, hi = std::min(line.size() - 1, i + 4);
      best.angle_deg = line_angle_deg(fold, line[hi] - line[lo]);
    }
  }
  return best;
}

Probe probe_mesh_crest(const hw_emul::RayCaster& meshes, const View& view, const Eigen::Vector2d& pixel,
                       const Eigen::Vector2d& normal, const ProbeParams& params) {
  Probe probe;
  const Eigen::Vector2d fold(-normal.y(), normal.x());
  const LineCrest centre = probe_line(meshes, view, pixel, normal, params);
  const Eigen::Vector2d before_at = pixel - params.side_offset_px * fold,
                        after_at = pixel + params.side_offset_px * fold;
  const double before = probe_line(meshes, view, before_at, normal, params).offset;
  const double after = probe_line(meshes, view, after_at, normal, params).offset;
  if (std::isnan(centre.offset) || std::isnan(before) || std::isnan(after)) return probe;
  probe.on_crest = true;
  probe.offset_px = std::fabs(centre.offset);
  probe.from_top_px = std::max({0.0, centre.top_first, -centre.top_last});
  probe.angle_deg = line_angle_deg(fold, (after_at + after * normal) - (before_at + before * normal));
  return probe;
}

ProbeCounts probe_points(const hw_emul::RayCaster& meshes, const View& view,
                         const std::vector<ridge::RidgePoint>& points, const ProbeParams& params) {
  ProbeCounts counts;
  for (const ridge::RidgePoint& p : points) {
    ++counts.points;
    const Probe probe =
        probe_mesh_crest(meshes, view, {p.x + p.offset_x, p.y + p.offset_y}, {p.normal_x, p.normal_y}, params);
    if (!probe.on_crest) continue;
    ++counts.on_crest;
    counts.within_1px += probe.offset_px <= 1;
    counts.within_1px_of_top += probe.from_top_px <= 1;
    counts.within_3px += probe.offset_px <= 3;
    counts.within_10deg += probe.angle_deg <= 10;
  }
  return counts;
}

}  // namespace weft::testing_crests
