// Procedural hanging garments for ARF training and evaluation (see arf_dataset.hpp).
#include "weft/harness/arf/arf_dataset.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "weft/engine/recognition/mean_curvature.hpp"
#include "weft/harness/check/random_cases.hpp"

namespace weft::harness {
namespace {
constexpr int section_points = 96;  // points on each cross-section's outline

// One class's shape, in metres and radians about the hanging axis (t = 0 at the gripper, 1 at the hem).
struct ClassShape {
  const char* name;
  float length;
  float width_top, width_bottom;                          // half widths of the cross-section
  float thickness;                                        // half thickness
  float protrusion_angle, protrusion_t, protrusion_size;  // a sleeve or leg: a bulge of the outline
  float grasp_angle, grasp_t;                             // the desired grasp point on the outline
};

// Fig. 3c's lowest points: towel corner; T-shirt sleeve and hem; shirt sleeve; shorts leg and waist
// corner; trousers leg. Shapes differ in length, taper and where the hanging-aside part is, as the real
// garments do; towels and T-shirts held at the hem are deliberately alike (the paper's confusion).
const std::vector<ClassShape>& shapes() {
  static const std::vector<ClassShape> s{
      {"towel/corner", 0.70f, 0.05f, 0.22f, 0.02f, 0.0f, 0.5f, 0.0f, 1.2f, 0.85f},
      {"tshirt/sleeve", 0.65f, 0.06f, 0.20f, 0.03f, 2.2f, 0.55f, 0.06f, -1.0f, 0.9f},
      {"tshirt/hem", 0.62f, 0.07f, 0.21f, 0.03f, 1.0f, 0.85f, 0.03f, 2.0f, 0.7f},
      {"shirt/sleeve", 0.85f, 0.04f, 0.22f, 0.03f, -2.0f, 0.4f, 0.08f, 0.5f, 0.95f},
      {"shorts/leg", 0.50f, 0.08f, 0.18f, 0.04f, 2.8f, 0.7f, 0.07f, -2.5f, 0.6f},
      {"shorts/waist", 0.48f, 0.12f, 0.14f, 0.04f, -1.2f, 0.8f, 0.09f, 1.7f, 0.95f},
      {"trousers/leg", 0.95f, 0.05f, 0.16f, 0.04f, 1.6f, 0.6f, 0.06f, -0.4f, 0.98f},
  };
  return s;
}

struct Instance {
  const ClassShape* shape;
  float scale;
  float turn;  // how the garment hangs turned on the gripper
  float sag;   // extra taper
};

// The outline point at angle φ (garment frame) of the cross-section at t, as (x, z) about the axis.
Eigen::Vector2f outline(const Instance& g, float t, float phi) {
  const ClassShape& s = *g.shape;
  const float a = g.scale * (s.width_top + (s.width_bottom - s.width_top) * std::pow(t, g.sag));
  const float b = g.scale * s.thickness * (0.5f + t);
  float r_x = a * std::cos(phi), r_z = b * std::sin(phi);
  const float da = std::remainder(phi - s.protrusion_angle, 2 * std::numbers::pi_v<float>), dt = t - s.protrusion_t;
  const float bulge = g.scale * s.protrusion_size * std::exp(-(da * da) / 0.15f - (dt * dt) / 0.02f);
  const float norm = std::max(1e-6f, std::hypot(std::cos(phi), std::sin(phi)));
  r_x += bulge * std::cos(phi) / norm;
  r_z += bulge * std::sin(phi) / norm;
  return {r_x, r_z};
}

// Garment-frame point at (t, φ) in the camera frame of a view rotated by `angle` about the gripper axis.
Eigen::Vector3f camera_point(const Instance& g, const Eigen::Vector3f& gripper, float t, float phi, float angle) {
  const Eigen::Vector2f o = outline(g, t, phi);
  const float c = std::cos(angle + g.turn), s = std::sin(angle + g.turn);
  return gripper + Eigen::Vector3f(c * o.x() + s * o.y(), t * g.scale * g.shape->length, -s * o.x() + c * o.y());
}

struct Rendered {
  Image<float> depth;
  arf::GarmentBox box;
};

// Per image row, the cross-section at that height is z-buffered as a closed polygon of outline points.
Rendered render(const Instance& g, const Eigen::Vector3f& gripper, float angle, const ArfDatasetOptions& o,
                CaseRandom& random) {
  Rendered r{Image<float>(o.width, o.height, 1, std::numeric_limits<float>::quiet_NaN()), {}};
  const float cx = o.width / 2.0f, cy = o.height / 2.0f;
  int x0 = o.width, y0 = o.height, x1 = -1, y1 = -1;
  for (int py = 0; py < o.height; ++py) {
    const float y_m = (py + 0.5f - cy) * gripper.z() / o.focal_px;
    const float t = (y_m - gripper.y()) / (g.scale * g.shape->length);
    if (t < 0 || t > 1) continue;
    std::vector<Eigen::Vector3f> ring;
    for (int k = 0; k < section_points; ++k)
      ring.push_back(camera_point(g, gripper, t, 2 * std::numbers::pi_v<float> * k / section_points, angle));
    for (int k = 0; k < section_points; ++k) {
      const Eigen::Vector3f& a = ring[k];
      const Eigen::Vector3f& b = ring[(k + 1) % section_points];
      const float ua = cx + o.focal_px * a.x() / a.z(), ub = cx + o.focal_px * b.x() / b.z();
      for (int px = std::max(0, static_cast<int>(std::ceil(std::min(ua, ub) - 0.5f)));
           px < o.width && px + 0.5f <= std::max(ua, ub); ++px) {
        const float w = ub == ua ? 0.0f : (px + 0.5f - ua) / (ub - ua);
        const float z = a.z() + w * (b.z() - a.z());
        float& d = r.depth.at(px, py);
        if (std::isnan(d) || z < d) d = z;
        x0 = std::min(x0, px), y0 = std::min(y0, py), x1 = std::max(x1, px), y1 = std::max(y1, py);
      }
    }
  }
  for (int py = 0; py < o.height; ++py) {
    for (int px = 0; px < o.width; ++px) {
      float& d = r.depth.at(px, py);
      if (!std::isnan(d)) d += static_cast<float>(random.uniform(-o.noise_m, o.noise_m));
      if (!std::isnan(d) && random.chance(0.01)) d = std::numeric_limits<float>::quiet_NaN();  // sensor dropouts
    }
  }
  r.box = x1 < 0 ? arf::GarmentBox{0, 0, o.width, o.height} : arf::GarmentBox{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  return r;
}

engine::ArfGarmentViews garment_views(const Instance& g, int cls, const Eigen::Vector3f& gripper,
                                      const ArfDatasetOptions& o, CaseRandom& random) {
  engine::ArfGarmentViews out;
  out.garment_class = cls;
  // render's pinhole, its principal point in pixel-index coordinates (pixel px spans [px, px + 1)).
  out.camera = {o.focal_px, o.focal_px, o.width / 2.0 - 0.5, o.height / 2.0 - 0.5, o.width, o.height};
  const ClassShape& s = *g.shape;
  for (int v = 0; v < o.viewpoints; ++v) {
    const float angle = 2 * std::numbers::pi_v<float> * v / o.viewpoints;
    Rendered r = render(g, gripper, angle, o, random);
    out.views.push_back(engine::arf_view_channels(r.depth.view(), o.focal_px));
    out.boxes.push_back(r.box);
    const Eigen::Vector3f grasp = camera_point(g, gripper, s.grasp_t, s.grasp_angle, angle);
    // The pose: the horizontal tangent of the outline at the grasp point (the gripper's approach lies in
    // the surface, parallel to the ground, §IV).
    const Eigen::Vector3f ahead = camera_point(g, gripper, s.grasp_t, s.grasp_angle + 0.05f, angle);
    out.grasp.push_back(grasp);
    out.pose.push_back((ahead - grasp).normalized());
    // Visible when the rendered surface at the point's pixel is the point itself (within 1.5 cm).
    const int px = static_cast<int>(o.width / 2.0f + o.focal_px * grasp.x() / grasp.z());
    const int py = static_cast<int>(o.height / 2.0f + o.focal_px * grasp.y() / grasp.z());
    const bool inside = px >= 0 && py >= 0 && px < o.width && py < o.height;
    const float seen = inside ? r.depth.at(px, py) : std::numeric_limits<float>::quiet_NaN();
    out.grasp_visible.push_back(inside && std::isfinite(seen) && std::abs(seen - grasp.z()) < 0.015f ? 1 : 0);
  }
  return out;
}

}  // namespace

std::vector<std::string> arf_class_names() {
  std::vector<std::string> names;
  for (const ClassShape& s : shapes()) names.emplace_back(s.name);
  return names;
}

ArfDataset synthetic_hanging_garments(const ArfDatasetOptions& options) {
  require(options.instances_per_class >= 1 && options.viewpoints >= 1 && options.viewpoints <= 256 &&
              options.width >= 8 && options.height >= 8 && options.focal_px > 0,
          ErrorCode::invalid_argument, "ARF dataset options out of range");
  ArfDataset data;
  data.classes = static_cast<int>(shapes().size());
  data.viewpoints = options.viewpoints;
  // The gripper above the image centre, 1.4 m away; garments hang down the image (+y).
  constexpr float distance_m = 1.4f;
  data.gripper = {0.0f, -0.8f * (options.height / 2.0f) * distance_m / options.focal_px, distance_m};
  CaseRandom random(options.seed);
  for (int i = 0; i < options.instances_per_class; ++i) {
    for (int c = 0; c < data.classes; ++c) {
      const Instance g{&shapes()[c], static_cast<float>(random.uniform(0.92, 1.08)),
                       static_cast<float>(random.uniform(0, 2 * std::numbers::pi_v<float>)),
                       static_cast<float>(random.uniform(0.7, 1.4))};
      data.garments.push_back(garment_views(g, c, data.gripper, options, random));
      for (int v = 0; v < options.viewpoints; ++v) {
        data.samples.push_back({static_cast<int>(data.garments.size()) - 1, v});
      }
    }
  }
  return data;
}

Eigen::Vector3f to_start_frame(const ArfDataset& data, const Eigen::Vector3f& value, int relative_viewpoint,
                               bool direction) {
  // View k saw the garment turned by a further k·2π/|V|; undo it about the gripper's vertical axis.
  const float angle =
      2 * std::numbers::pi_v<float> * static_cast<float>(relative_viewpoint) / static_cast<float>(data.viewpoints);
  const float c = std::cos(angle), s = std::sin(angle);
  const Eigen::Vector3f v = direction ? value : Eigen::Vector3f(value - data.gripper);
  // camera_point rotates (x, z) by R = [c s; −s c]; its inverse is the transpose.
  const Eigen::Vector3f back(c * v.x() - s * v.z(), v.y(), s * v.x() + c * v.z());
  return direction ? back : Eigen::Vector3f(back + data.gripper);
}

}  // namespace weft::harness
