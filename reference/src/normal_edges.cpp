// Reference normal-based edge detection: the five steps of kernels/include/weft/kernels/normal_edges.hpp,
// one full-image pass each, with explicit bounds tests for "outside the image is invalid". Built with
// -ffp-contract=off so no product and sum fuse into an FMA the other backends would not perform.
#include "weft/reference/normal_edges.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace weft::reference {
namespace {

constexpr float nan = std::numeric_limits<float>::quiet_NaN();
constexpr float inf = std::numeric_limits<float>::infinity();

struct Vec3 {
  float x, y, z;
};

class Plane {
 public:
  Plane(int width, int height) : width_(width), height_(height), v_(static_cast<std::size_t>(width) * height, nan) {}
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  // NaN outside the image.
  float get(int x, int y) const { return inside(x, y) ? v_[index(x, y)] : nan; }
  void set(int x, int y, float value) { v_[index(x, y)] = value; }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  int width_, height_;
  std::vector<float> v_;
};

bool valid_depth(float z) { return z > 0.0f && z < inf; }

// Step 1.
Plane temporal_mean(ConstImageView<float> frames) {
  Plane t(frames.width, frames.height);
  for (int y = 0; y < frames.height; ++y)
    for (int x = 0; x < frames.width; ++x) {
      float sum = 0.0f;
      int n = 0;
      for (int i = 0; i < frames.planes; ++i) {
        const float z = frames.at(x, y, i);
        if (!valid_depth(z)) continue;
        sum += z;
        ++n;
      }
      if (n > 0) t.set(x, y, sum / static_cast<float>(n));
    }
  return t;
}

// Step 2.
Plane spatial_mean(const Plane& t, int width, int height, int r) {
  Plane s(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (std::isnan(t.get(x, y))) continue;
      float sum = 0.0f;
      int n = 0;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const float v = t.get(x + dx, y + dy);
          if (std::isnan(v)) continue;
          sum += v;
          ++n;
        }
      s.set(x, y, sum / static_cast<float>(n));
    }
  return s;
}

// Step 3.
Vec3 point(const Plane& s, int u, int v, float cx, float cy, float inv_fx, float inv_fy) {
  const float z = s.get(u, v);
  const float px = ((static_cast<float>(u) - cx) * z) * inv_fx;
  const float py = ((static_cast<float>(v) - cy) * z) * inv_fy;
  return {px, py, z};
}

struct Normals {
  Plane x, y, z;  // NaN in x where invalid
};

// Step 4.
Normals plane_normals(const Plane& s, int width, int height, float cx, float cy, float inv_fx, float inv_fy) {
  Normals n{Plane(width, height), Plane(width, height), Plane(width, height)};
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const Vec3 p = point(s, u, v, cx, cy, inv_fx, inv_fy);
      const Vec3 right = point(s, u + 1, v, cx, cy, inv_fx, inv_fy);
      const Vec3 down = point(s, u, v + 1, cx, cy, inv_fx, inv_fy);
      const Vec3 a{right.x - p.x, right.y - p.y, right.z - p.z};
      const Vec3 b{down.x - p.x, down.y - p.y, down.z - p.z};
      const Vec3 m{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
      const float length2 = (m.x * m.x + m.y * m.y) + m.z * m.z;
      if (!(length2 > 0.0f && length2 < inf)) continue;  // NaN fails too
      const float length = std::sqrt(length2);
      n.x.set(u, v, m.x / length);
      n.y.set(u, v, m.y / length);
      n.z.set(u, v, m.z / length);
    }
  return n;
}

// Step 5.
bool is_edge(const Normals& n, int u, int v, float threshold) {
  const float nx = n.x.get(u, v), ny = n.y.get(u, v), nz = n.z.get(u, v);
  if (std::isnan(nx)) return false;
  float sum = 0.0f;
  int count = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const float qx = n.x.get(u + dx, v + dy);
      if (std::isnan(qx)) continue;
      sum += (nx * qx + ny * n.y.get(u + dx, v + dy)) + nz * n.z.get(u + dx, v + dy);
      ++count;
    }
  return count > 0 && sum / static_cast<float>(count) < threshold;
}

}  // namespace

void normal_edges(ConstImageView<float> frames, float cx, float cy, float inv_fx, float inv_fy, int spatial_radius,
                  float threshold, ImageView<std::uint8_t> edges) {
  const int width = frames.width, height = frames.height;
  const Plane t = temporal_mean(frames);
  const Plane s = spatial_mean(t, width, height, spatial_radius);
  const Normals n = plane_normals(s, width, height, cx, cy, inv_fx, inv_fy);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) edges.at(u, v) = is_edge(n, u, v, threshold) ? normal_edges_edge_value : 0;
}

}  // namespace weft::reference
