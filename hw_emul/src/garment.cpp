// Garment meshes: a flat outline is sampled (boundary at the vertex spacing, interior on a grid), Delaunay-
// triangulated with OpenCV's Subdiv2D, and doubled into a front and a back layer that share the boundary
// vertices along seams and keep separate ones along openings. The cap is a tube closed by a dome.
#include "weft/hw_emul/garment.hpp"

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>
#include <utility>

#include "garment_outline.hpp"
#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {

struct Sample {
  Eigen::Vector2f p;
  bool sewn;  // on a seam: one vertex shared by both layers
};

std::vector<Sample> sample_outline(const GarmentOutline& o, float spacing) {
  std::vector<Sample> samples;
  const std::size_t n = o.corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f a = o.corners[i], b = o.corners[(i + 1) % n];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    const bool previous_open = o.edge_is_opening[(i + n - 1) % n];
    // A corner is sewn unless both edges meeting there are openings (e.g. the front of the neckline).
    samples.push_back({a, !(o.edge_is_opening[i] && previous_open)});
    for (int s = 1; s < steps; ++s)
      samples.push_back({a + (b - a) * (static_cast<float>(s) / steps), !o.edge_is_opening[i]});
  }
  return samples;
}

std::vector<cv::Point2f> to_cv(const std::vector<Eigen::Vector2f>& points) {
  std::vector<cv::Point2f> out;
  for (const auto& p : points) out.emplace_back(p.x(), p.y());
  return out;
}

// Interior grid points at least half a spacing away from the outline.
void add_interior(const GarmentOutline& o, float spacing, std::vector<Sample>& samples) {
  const std::vector<cv::Point2f> polygon = to_cv(o.corners);
  const cv::Rect2f box = cv::boundingRect(polygon);
  for (float y = box.y + spacing / 2; y < box.y + box.height; y += spacing) {
    for (float x = box.x + spacing / 2; x < box.x + box.width; x += spacing) {
      if (cv::pointPolygonTest(polygon, {x, y}, true) > 0.5 * spacing) samples.push_back({{x, y}, false});
    }
  }
}

// Delaunay triangles (as sample indices) whose centroid lies inside the outline, counter-clockwise.
std::vector<std::array<int, 3>> triangulate(const GarmentOutline& o, const std::vector<Sample>& samples) {
  const std::vector<cv::Point2f> polygon = to_cv(o.corners);
  const cv::Rect2f box = cv::boundingRect(polygon);
  cv::Subdiv2D subdiv(cv::Rect(static_cast<int>(std::floor(box.x)) - 1, static_cast<int>(std::floor(box.y)) - 1,
                               static_cast<int>(std::ceil(box.width)) + 3,
                               static_cast<int>(std::ceil(box.height)) + 3));
  // getTriangleList returns the inserted coordinates exactly, so they map back to samples by value.
  std::map<std::pair<float, float>, int> sample_at;
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) {
    subdiv.insert(cv::Point2f(samples[i].p.x(), samples[i].p.y()));
    sample_at.emplace(std::pair{samples[i].p.x(), samples[i].p.y()}, i);
  }
  std::vector<std::array<int, 3>> triangles;
  std::vector<cv::Vec6f> list;
  subdiv.getTriangleList(list);
  for (const cv::Vec6f& t : list) {
    std::array<int, 3> tri{};
    bool known = true;
    for (int k = 0; k < 3; ++k) {
      const auto it = sample_at.find({t[2 * k], t[2 * k + 1]});
      known &= it != sample_at.end();  // Subdiv2D's outer virtual vertices are not samples
      tri[k] = known ? it->second : 0;
    }
    if (!known) continue;
    const Eigen::Vector2f a = samples[tri[0]].p, b = samples[tri[1]].p, c = samples[tri[2]].p;
    const Eigen::Vector2f centroid = (a + b + c) / 3;
    if (cv::pointPolygonTest(polygon, {centroid.x(), centroid.y()}, false) <= 0) continue;
    const float area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area2) < 1e-10f) continue;
    if (area2 < 0) std::swap(tri[1], tri[2]);
    triangles.push_back(tri);
  }
  return triangles;
}

void build_layers(const GarmentOutline& o, GarmentType type, const GarmentOptions& options, Garment& g) {
  std::vector<Sample> samples = sample_outline(o, options.vertex_spacing_m);
  const std::size_t boundary_count = samples.size();
  add_interior(o, options.vertex_spacing_m, samples);
  const auto triangles = triangulate(o, samples);

  const std::vector<cv::Point2f> polygon = to_cv(o.corners);
  const cv::Rect2f box = cv::boundingRect(polygon);
  const auto uv_of = [&](const Eigen::Vector2f& p, float layer_offset) {
    return Eigen::Vector2f(layer_offset + 0.5f * (p.x() - box.x) / box.width, (p.y() - box.y) / box.height);
  };

  const float half_gap = o.single_layer ? 0.0f : 0.5f * options.layer_gap_m;
  std::vector<int> front(samples.size()), back(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const bool shared = o.single_layer || (i < boundary_count && samples[i].sewn);
    front[i] = static_cast<int>(g.mesh.vertices.size());
    g.mesh.vertices.emplace_back(samples[i].p.x(), samples[i].p.y(), shared ? 0.0f : half_gap);
    g.mesh.uv.push_back(uv_of(samples[i].p, 0.0f));
  }
  for (std::size_t i = 0; i < samples.size() && !o.single_layer; ++i) {
    const bool shared = i < boundary_count && samples[i].sewn;
    if (shared) {
      back[i] = front[i];
      continue;
    }
    back[i] = static_cast<int>(g.mesh.vertices.size());
    g.mesh.vertices.emplace_back(samples[i].p.x(), samples[i].p.y(), -half_gap);
    g.mesh.uv.push_back(uv_of(samples[i].p, 0.5f));
  }
  for (const auto& t : triangles) {
    const Eigen::Vector2f centroid = (samples[t[0]].p + samples[t[1]].p + samples[t[2]].p) / 3;
    const GarmentPart part = part_at(o, type, centroid);
    g.mesh.triangles.emplace_back(front[t[0]], front[t[1]], front[t[2]]);
    g.triangle_parts.push_back(part);
    if (o.single_layer) continue;
    g.mesh.triangles.emplace_back(back[t[0]], back[t[2]], back[t[1]]);  // the back layer faces -z
    g.triangle_parts.push_back(part);
  }
  for (const auto& [name, point] : o.landmarks) {
    int best = 0;
    float best_distance = INFINITY;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const float d = (samples[i].p - point).squaredNorm();
      if (d < best_distance) best_distance = d, best = front[i];
    }
    g.landmarks[name] = best;
  }
}

// A knit cap: a tube of radius r and height h (open at the rim, z = 0) closed by a dome on top.
void build_cap(float scale, const GarmentOptions& options, Garment& g) {
  const float radius = 0.09f * scale, height = 0.10f * scale;
  const int around = std::max(12, static_cast<int>(2 * std::numbers::pi_v<float> * radius / options.vertex_spacing_m));
  const int rings_tube = std::max(2, static_cast<int>(height / options.vertex_spacing_m));
  const int rings_dome =
      std::max(3, static_cast<int>(0.5f * std::numbers::pi_v<float> * radius / options.vertex_spacing_m));
  const int rings = rings_tube + rings_dome;
  for (int r = 0; r <= rings; ++r) {
    float ring_radius, z;
    if (r <= rings_tube) {
      ring_radius = radius;
      z = height * r / rings_tube;
    } else {
      const float phi = 0.5f * std::numbers::pi_v<float> * (r - rings_tube) / rings_dome;
      ring_radius = radius * std::cos(phi);
      z = height + radius * std::sin(phi);
    }
    const int count = r == rings ? 1 : around;  // the dome's apex is one vertex
    for (int a = 0; a < count; ++a) {
      const float theta = 2 * std::numbers::pi_v<float> * a / around;
      g.mesh.vertices.emplace_back(ring_radius * std::cos(theta), ring_radius * std::sin(theta), z);
      g.mesh.uv.emplace_back(static_cast<float>(a) / around, static_cast<float>(r) / rings);
    }
  }
  const auto index = [&](int r, int a) { return r == rings ? rings * around : r * around + (a % around); };
  for (int r = 0; r < rings; ++r) {
    for (int a = 0; a < around; ++a) {
      const GarmentPart part = r < rings_tube ? GarmentPart::body : GarmentPart::crown;
      // Outward-facing: counter-clockwise seen from outside the tube.
      g.mesh.triangles.emplace_back(index(r, a), index(r, a + 1), index(r + 1, a + 1));
      g.triangle_parts.push_back(part);
      if (r + 1 < rings) {
        g.mesh.triangles.emplace_back(index(r, a), index(r + 1, a + 1), index(r + 1, a));
        g.triangle_parts.push_back(part);
      }
    }
  }
  g.landmarks["rim_front"] = index(0, 0);
  g.landmarks["rim_back"] = index(0, around / 2);
  g.landmarks["crown_top"] = index(rings, 0);
}

const std::array<Eigen::Vector3f, 6> palette{{{0.75f, 0.15f, 0.12f},
                                              {0.15f, 0.30f, 0.65f},
                                              {0.85f, 0.80f, 0.70f},
                                              {0.20f, 0.55f, 0.25f},
                                              {0.25f, 0.25f, 0.28f},
                                              {0.90f, 0.60f, 0.15f}}};

}  // namespace

std::string_view to_string(GarmentType type) {
  switch (type) {
    case GarmentType::towel: return "towel";
    case GarmentType::tshirt: return "tshirt";
    case GarmentType::shirt: return "shirt";
    case GarmentType::polo: return "polo";
    case GarmentType::sweater: return "sweater";
    case GarmentType::shorts: return "shorts";
    case GarmentType::trousers: return "trousers";
    case GarmentType::cap: return "cap";
  }
  return "?";
}

GarmentType parse_garment_type(std::string_view name) {
  for (GarmentType t : {GarmentType::towel, GarmentType::tshirt, GarmentType::shirt, GarmentType::polo,
                        GarmentType::sweater, GarmentType::shorts, GarmentType::trousers, GarmentType::cap}) {
    if (name == to_string(t)) return t;
  }
  throw Error(ErrorCode::invalid_argument, "unknown garment type '" + std::string(name) + "'");
}

Garment make_garment(GarmentType type, std::uint64_t seed, const GarmentOptions& options) {
  require(options.vertex_spacing_m > 0.002f && options.size_scale > 0.1f && options.layer_gap_m >= 0,
          ErrorCode::invalid_argument, "garment options out of range (spacing > 2 mm, scale > 0.1, gap >= 0)");
  std::mt19937_64 random(seed);
  const auto vary = [&] { return 0.92f + 0.16f * static_cast<float>(random() >> 11) * 0x1.0p-53f; };
  Garment g;
  g.type = type;
  const float width_scale = options.size_scale * vary(), length_scale = options.size_scale * vary();
  g.colour = palette[random() % palette.size()];
  g.stripe_count = (random() % 3 == 0) ? static_cast<int>(3 + random() % 6) : 0;
  if (type == GarmentType::cap) {
    build_cap(width_scale, options, g);
  } else {
    build_layers(flat_outline(type, width_scale, length_scale), type, options, g);
  }
  validate(g.mesh, "procedural garment");
  return g;
}

TriangleMesh rest_mesh(const Garment& garment) {
  TriangleMesh rest = garment.mesh;
  if (!garment.rest_vertices.empty()) {
    require(garment.rest_vertices.size() == rest.vertices.size(), ErrorCode::size_mismatch,
            "garment: rest shape and mesh have different vertex counts");
    rest.vertices = garment.rest_vertices;
  }
  return rest;
}

TriangleMesh combined_rest_mesh(const std::vector<Garment>& garments, std::vector<int>& first_vertex) {
  TriangleMesh all;
  for (const Garment& g : garments) {
    const int offset = static_cast<int>(all.vertices.size());
    first_vertex.push_back(offset);
    const TriangleMesh rest = rest_mesh(g);
    all.vertices.insert(all.vertices.end(), rest.vertices.begin(), rest.vertices.end());
    for (const auto& t : rest.triangles) all.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  }
  return all;
}

Garment moved_to(const Garment& garment, const std::vector<Eigen::Vector3f>& positions) {
  require(positions.size() == garment.mesh.vertices.size(), ErrorCode::size_mismatch,
          "garment: wrong number of positions");
  Garment moved = garment;
  if (moved.rest_vertices.empty()) moved.rest_vertices = garment.mesh.vertices;
  moved.mesh.vertices = positions;
  return moved;
}

}  // namespace weft::hw_emul
