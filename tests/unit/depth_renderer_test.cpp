// The emulated camera: exact depth on analytic scenes, Embree against brute-force ray–triangle tests, the
// sensor model's statistics, and bit-identical frames for the same seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>

#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/named_scenes.hpp"
#include "weft/hw_emul/ray_caster.hpp"

namespace weft::hw_emul {
namespace {

CameraIntrinsics small_camera() { return CameraIntrinsics{160, 160, 79.5, 59.5, 160, 120}; }

// A square plate facing the camera at distance z0 (camera at the origin looking along world +z).
Scene fronto_parallel_plane(float z0) {
  Scene scene;
  scene.camera = small_camera();
  SceneObject plate;
  plate.mesh.vertices = {{-5, -5, z0}, {5, -5, z0}, {5, 5, z0}, {-5, 5, z0}};
  plate.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  plate.triangle_parts = {0, 0};
  scene.objects.push_back(plate);
  return scene;
}

SensorModel exact() {
  SensorModel m;
  m.enabled = false;
  return m;
}

TEST(DepthRenderer, PlaneDepthIsExact) {
  const RenderedFrame f = DepthRenderer(fronto_parallel_plane(1.25f)).render(1, exact());
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) ASSERT_NEAR(f.true_depth_m.at(u, v), 1.25f, 2e-6f) << u << "," << v;
  EXPECT_EQ(f.depth_mm.at(80, 60), 1250);
}

// A tessellated sphere: depth matches the analytic ray–sphere intersection within the tessellation's sagitta.
TEST(DepthRenderer, SphereDepthMatchesTheAnalyticIntersection) {
  const float radius = 0.2f, distance = 1.0f;
  const int rings = 64, segments = 128;
  Scene scene;
  scene.camera = small_camera();
  SceneObject sphere;
  for (int r = 0; r <= rings; ++r) {
    const float phi = std::numbers::pi_v<float> * r / rings;
    for (int s = 0; s < segments; ++s) {
      const float theta = 2 * std::numbers::pi_v<float> * s / segments;
      sphere.mesh.vertices.emplace_back(radius * std::sin(phi) * std::cos(theta),
                                        radius * std::sin(phi) * std::sin(theta), distance + radius * std::cos(phi));
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int a = r * segments + s, b = r * segments + (s + 1) % segments;
      sphere.mesh.triangles.emplace_back(a, b + segments, b);
      sphere.mesh.triangles.emplace_back(a, a + segments, b + segments);
    }
  }
  sphere.triangle_parts.assign(sphere.mesh.triangles.size(), 0);
  scene.objects.push_back(sphere);
  const RenderedFrame f = DepthRenderer(scene).render(1, exact());
  const float sagitta =
      radius * (1 - std::cos(std::numbers::pi_v<float> / rings));  // worst distance of a facet below the sphere
  int hits = 0;
  const CameraIntrinsics c = scene.camera;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3f d(static_cast<float>((u - c.cx) / c.fx), static_cast<float>((v - c.cy) / c.fy), 1.0f);
      // |t·d − centre|² = r² with centre (0, 0, distance), nearest root.
      const float a = d.squaredNorm(), b = -2 * distance, cc = distance * distance - radius * radius;
      const float disc = b * b - 4 * a * cc;
      const float depth = f.true_depth_m.at(u, v);
      if (disc < 0.02f * b * b) continue;  // skip rays near the silhouette, where facets and sphere part ways
      ++hits;
      const float t = (-b - std::sqrt(disc)) / (2 * a);
      ASSERT_FALSE(std::isnan(depth)) << u << "," << v;
      EXPECT_NEAR(depth, t, 1.5f * sagitta / std::sqrt(a) + 1e-5f) << u << "," << v;
    }
  }
  EXPECT_GT(hits, 1000);
}

// Möller–Trumbore, the textbook ray–triangle test, as the independent witness for Embree.
std::optional<float> brute_force_hit(const TriangleMesh& mesh, const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
  std::optional<float> best;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices[t[0]], e1 = mesh.vertices[t[1]] - a, e2 = mesh.vertices[t[2]] - a;
    const Eigen::Vector3f p = d.cross(e2);
    const float det = e1.dot(p);
    if (std::abs(det) < 1e-12f) continue;
    const Eigen::Vector3f s = o - a;
    const float u = s.dot(p) / det;
    const Eigen::Vector3f q = s.cross(e1);
    const float v = d.dot(q) / det;
    const float dist = e2.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1 || dist <= 0) continue;
    if (!best || dist < *best) best = dist;
  }
  return best;
}

TEST(DepthRenderer, EmbreeAgreesWithBruteForceOnAGarment) {
  Scene scene;
  scene.camera = small_camera();
  Garment g = make_garment(GarmentType::tshirt, 9);
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.translate(Eigen::Vector3f(0, -0.35f, 1.1f));
  pose.rotate(Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitX()));
  add_garment(scene, g, pose);
  const RenderedFrame f = DepthRenderer(scene).render(1, exact());
  const CameraIntrinsics c = scene.camera;
  int compared = 0;
  for (int v = 0; v < c.height; v += 3) {
    for (int u = 0; u < c.width; u += 3) {
      const Eigen::Vector3f d(static_cast<float>((u - c.cx) / c.fx), static_cast<float>((v - c.cy) / c.fy), 1.0f);
      const std::optional<float> expected = brute_force_hit(scene.objects[0].mesh, Eigen::Vector3f::Zero(), d);
      const float depth = f.true_depth_m.at(u, v);
      ASSERT_EQ(expected.has_value(), !std::isnan(depth)) << u << "," << v;
      if (expected) {
        EXPECT_NEAR(depth, *expected, 1e-4f) << u << "," << v;
      }
      compared += expected.has_value();
    }
  }
  EXPECT_GT(compared, 50);
}

// Smooth cloth (SceneObject::smooth): Embree's Catmull–Clark limit surface over the garment's triangles. On
// a garment tilted before the camera it stays within a millimetre of the flat facets away from the seams,
// and every hit keeps its triangle's part label and barycentric coordinates inside that triangle.
TEST(DepthRenderer, SmoothGarmentStaysOnItsFacetsAndKeepsItsLabels) {
  Scene scene;
  scene.camera = small_camera();
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.translate(Eigen::Vector3f(0, -0.35f, 1.1f));
  pose.rotate(Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitX()));
  add_garment(scene, make_garment(GarmentType::tshirt, 9), pose);
  const RenderedFrame flat = DepthRenderer(scene).render(1, exact());
  smooth_garments(scene);
  ASSERT_TRUE(scene.objects[0].smooth);
  const RenderedFrame smooth = DepthRenderer(scene).render(1, exact());
  const RayCaster caster(scene);
  const CameraIntrinsics c = scene.camera;
  int both = 0, near = 0, flat_hits = 0, smooth_hits = 0;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const float a = flat.true_depth_m.at(u, v), b = smooth.true_depth_m.at(u, v);
      flat_hits += !std::isnan(a);
      smooth_hits += !std::isnan(b);
      if (std::isnan(b)) continue;
      const Eigen::Vector3f d(static_cast<float>((u - c.cx) / c.fx), static_cast<float>((v - c.cy) / c.fy), 1.0f);
      const RayHit hit = caster.cast(Eigen::Vector3f::Zero(), d);
      ASSERT_TRUE(hit.found) << u << "," << v;
      EXPECT_GE(hit.u, -1e-4f) << u << "," << v;
      EXPECT_GE(hit.v, -1e-4f) << u << "," << v;
      EXPECT_LE(hit.u + hit.v, 1 + 1e-4f) << u << "," << v;
      EXPECT_EQ(smooth.labels.at(u, v, 1), scene.objects[0].triangle_parts[hit.triangle]) << u << "," << v;
      if (std::isnan(a)) continue;
      ++both;
      near += std::abs(a - b) < 1e-3f;
    }
  }
  EXPECT_GT(both, 2000);
  EXPECT_GT(near, 0.9 * both);               // the rest lie along the seams, which the limit surface rounds
  EXPECT_GT(smooth_hits, 0.95 * flat_hits);  // the open boundaries shrink a little, no more
}

// A sheet bent into a sharp roof (a 90° crease, 2 cm edges) and a table under it: flat, the depth across the
// crease has a kink; smooth, the crease is rounded, so the slope changes over many pixels; the table, a
// prop, stays flat.
TEST(DepthRenderer, SmoothClothRoundsACreaseAndLeavesPropsFlat) {
  Scene scene;
  scene.camera = small_camera();
  scene.camera_to_world = look_at({0, 0, 0.6f}, {0, 0, 0}, {0, 1, 0});
  add_table(scene, 1.0f, 1.0f);
  SceneObject sheet;
  const int n = 11;  // vertices per side, 2 cm apart
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float x = 0.02f * static_cast<float>(i - n / 2), y = 0.02f * static_cast<float>(j - n / 2);
      sheet.mesh.vertices.emplace_back(x, y, 0.15f - std::abs(x));
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      sheet.mesh.triangles.emplace_back(a, a + 1, a + n + 1);
      sheet.mesh.triangles.emplace_back(a, a + n + 1, a + n);
    }
  }
  sheet.triangle_parts.assign(sheet.mesh.triangles.size(), 1);
  sheet.garment_id = 1;
  scene.objects.push_back(sheet);
  scene.garment_types.push_back(GarmentType::towel);
  const RenderedFrame flat = DepthRenderer(scene).render(1, exact());
  smooth_garments(scene);
  EXPECT_FALSE(scene.objects[0].smooth);
  const RenderedFrame smooth = DepthRenderer(scene).render(1, exact());
  // The largest change of slope between neighbouring pixels across the crest, along the image row.
  const auto sharpest_bend = [](const RenderedFrame& f, int row) {
    float worst = 0;
    for (int u = 65; u <= 95; ++u) {
      const float bend = f.true_depth_m.at(u - 1, row) - 2 * f.true_depth_m.at(u, row) + f.true_depth_m.at(u + 1, row);
      worst = std::max(worst, std::abs(bend));
    }
    return worst;
  };
  const float flat_bend = sharpest_bend(flat, 60), smooth_bend = sharpest_bend(smooth, 60);
  // Measured: 2.85 mm flat (the slope turns from −2.8 to +2.8 mm per pixel at one pixel), 0.95 mm smooth
  // (the limit surface's rounded top, about a centimetre in radius, bends over three pixels or so).
  EXPECT_GT(flat_bend, 2e-3f);
  EXPECT_LT(smooth_bend, 0.5f * flat_bend);
  for (int u = 0; u < 160; ++u) {  // the table's row beyond the sheet
    ASSERT_EQ(flat.true_depth_m.at(u, 2), smooth.true_depth_m.at(u, 2)) << u;
  }
}

// Sensor noise: over a plane at 1.5 m, unquantized depth scatters with the model's axial σ(z).
TEST(DepthRenderer, AxialNoiseHasTheModelledSpread) {
  const float z0 = 1.5f;
  SensorModel model;
  model.disparity_step_px = 0;
  const RenderedFrame f = DepthRenderer(fronto_parallel_plane(z0)).render(77, model);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      if (f.depth_mm.at(u, v) == 0) continue;
      const double z = f.depth_mm.at(u, v) / 1000.0;
      sum += z, sum2 += z * z, ++n;
    }
  }
  ASSERT_EQ(n, 160 * 120);  // nothing grazing or shadowed on a fronto-parallel plane
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const double sigma = model.axial_a + model.axial_b * (z0 - model.axial_c) * (z0 - model.axial_c);
  const double expected_sd = std::sqrt(sigma * sigma + 0.001 * 0.001 / 12);  // + rounding to whole mm
  EXPECT_NEAR(mean, z0, 0.0005);
  EXPECT_NEAR(sd, expected_sd, 0.05 * expected_sd);
}

// Quantized depth only takes the values f·b / (k · step) of whole disparity steps k (then rounded to mm).
TEST(DepthRenderer, DepthIsQuantizedToDisparitySteps) {
  const SensorModel model;
  const RenderedFrame f = DepthRenderer(fronto_parallel_plane(1.2f)).render(5, model);
  const double fb = small_camera().fx * model.baseline_m;
  int levels_seen = 0;
  for (int v = 0; v < 120; v += 7) {
    for (int u = 0; u < 160; u += 7) {
      const double z = f.depth_mm.at(u, v) / 1000.0;
      const double k = fb / z / model.disparity_step_px;
      const double z_level = fb / (std::round(k) * model.disparity_step_px);
      EXPECT_NEAR(z, z_level, 0.0005 + 1e-9) << u << "," << v;
      ++levels_seen;
    }
  }
  EXPECT_GT(levels_seen, 100);
}

TEST(DepthRenderer, GrazingSurfacesReturnNothing) {
  // A wall through (0, 0, 1) whose normal is 85° from the optical axis: grazing at the image centre.
  Scene scene;
  scene.camera = small_camera();
  const Eigen::Vector3f n(std::sin(1.4835f), 0, std::cos(1.4835f));
  const Eigen::Vector3f along = Eigen::Vector3f::UnitY().cross(n), c(0, 0, 1);
  SceneObject wall;
  wall.mesh.vertices = {c - 3 * along - 3 * Eigen::Vector3f::UnitY(), c + 3 * along - 3 * Eigen::Vector3f::UnitY(),
                        c + 3 * along + 3 * Eigen::Vector3f::UnitY(), c - 3 * along + 3 * Eigen::Vector3f::UnitY()};
  wall.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  wall.triangle_parts = {0, 0};
  scene.objects.push_back(wall);
  const DepthRenderer renderer(scene);
  const RenderedFrame noisy = renderer.render(1), clean = renderer.render(1, exact());
  for (int v = 50; v < 70; ++v) {
    for (int u = 75; u < 85; ++u) {
      EXPECT_GT(clean.depth_mm.at(u, v), 0) << u << "," << v;
      EXPECT_EQ(noisy.depth_mm.at(u, v), 0) << u << "," << v;
    }
  }
}

// The IR projector sits 7.5 cm to the camera's right, so a box in front of a wall shadows a strip of the
// wall beside it: about f·b·(1/z_box − 1/z_wall) = 160·0.075·(1/1 − 1/2) = 6 pixels wide.
TEST(DepthRenderer, ProjectorShadowIsMissing) {
  Scene scene = fronto_parallel_plane(2.0f);
  add_box(scene, {0, 0, 1.0f}, {0.1f, 0.1f, 0.02f}, {1, 1, 1});
  const DepthRenderer renderer(scene);
  const RenderedFrame noisy = renderer.render(1), clean = renderer.render(1, exact());
  int shadowed = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      const bool wall = std::abs(clean.true_depth_m.at(u, v) - 2.0f) < 1e-3f;
      shadowed += wall && noisy.depth_mm.at(u, v) == 0;
    }
  }
  const int box_rows = static_cast<int>(0.2 * 160 / 0.98);  // the box's height in pixels
  EXPECT_NEAR(shadowed, 6 * box_rows, 2 * box_rows);
}

TEST(DepthRenderer, SameSeedGivesIdenticalFrames) {
  const Scene scene = make_named_scene("tshirt-table", 4);
  const DepthRenderer renderer(scene);
  const RenderedFrame a = renderer.render(11), b = renderer.render(11), c = renderer.render(12);
  EXPECT_TRUE(a.depth_mm == b.depth_mm);
  EXPECT_TRUE(a.rgb == b.rgb);
  EXPECT_TRUE(a.labels == b.labels);
  EXPECT_FALSE(a.depth_mm == c.depth_mm);
}

TEST(NamedScenes, EverySceneShowsItsFirstGarment) {
  for (const NamedScene& s : named_scenes()) {
    const RenderedFrame f = DepthRenderer(make_named_scene(s.name, 2)).render(2);
    int garment_pixels = 0, valid = 0;
    for (int v = 0; v < f.labels.height(); ++v)
      for (int u = 0; u < f.labels.width(); ++u)
        garment_pixels += f.labels.at(u, v, 0) == 1, valid += f.depth_mm.at(u, v) > 0;
    EXPECT_GT(garment_pixels, 5000) << s.name;
    EXPECT_GT(valid, garment_pixels / 2) << s.name;
  }
  EXPECT_THROW(make_named_scene("no-such-scene", 1), Error);
}

}  // namespace
}  // namespace weft::hw_emul
