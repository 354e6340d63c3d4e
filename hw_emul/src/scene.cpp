// Building scenes: garments placed by a pose, a table, box props, and camera placement.
#include "weft/hw_emul/scene.hpp"

#include <cmath>
#include <numbers>

#include "weft/core/error.hpp"

namespace weft::hw_emul {

int add_garment(Scene& scene, const Garment& garment, const Eigen::Isometry3f& pose) {
  SceneObject object;
  object.mesh = garment.mesh;
  for (Eigen::Vector3f& v : object.mesh.vertices) v = pose * v;
  for (GarmentPart part : garment.triangle_parts) object.triangle_parts.push_back(static_cast<std::uint8_t>(part));
  object.garment_id = static_cast<int>(scene.garment_types.size()) + 1;
  object.colour = garment.colour;
  object.stripe_count = garment.stripe_count;
  scene.garment_types.push_back(garment.type);
  for (const auto& [name, vertex] : garment.landmarks) {
    scene.landmarks["garment" + std::to_string(object.garment_id) + "/" + name] = object.mesh.vertices[vertex];
  }
  scene.objects.push_back(std::move(object));
  return scene.objects.back().garment_id;
}

void smooth_garments(Scene& scene) {
  for (SceneObject& object : scene.objects) object.smooth = object.garment_id > 0;
}

void add_box(Scene& scene, const Eigen::Vector3f& centre, const Eigen::Vector3f& half, const Eigen::Vector3f& colour) {
  SceneObject box;
  for (int i = 0; i < 8; ++i) {
    box.mesh.vertices.emplace_back(centre.x() + ((i & 1) ? half.x() : -half.x()),
                                   centre.y() + ((i & 2) ? half.y() : -half.y()),
                                   centre.z() + ((i & 4) ? half.z() : -half.z()));
  }
  // Two outward-facing triangles per face (vertex bit 0 = +x, bit 1 = +y, bit 2 = +z).
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    box.mesh.triangles.emplace_back(f[0], f[1], f[2]);
    box.mesh.triangles.emplace_back(f[0], f[2], f[3]);
  }
  box.triangle_parts.assign(box.mesh.triangles.size(), 0);
  box.colour = colour;
  scene.objects.push_back(std::move(box));
}

void add_table(Scene& scene, float size_x_m, float size_y_m) {
  add_box(scene, {0, 0, -0.02f}, {size_x_m / 2, size_y_m / 2, 0.02f}, {0.55f, 0.42f, 0.30f});
}

void add_capsule(Scene& scene, const Capsule& capsule, const Eigen::Vector3f& colour, int sides) {
  require(sides >= 3 && capsule.radius_m > 0, ErrorCode::invalid_argument, "add_capsule: needs 3 sides and a radius");
  Eigen::Vector3f axis = capsule.b - capsule.a;
  if (axis.norm() < 1e-6f) axis = Eigen::Vector3f(0, 0, 2 * capsule.radius_m);  // a knob: a short upright drum
  const Eigen::Vector3f unit = axis.normalized();
  const Eigen::Vector3f start = capsule.a - capsule.radius_m * unit;  // cover the round ends too
  const Eigen::Vector3f end = capsule.a + axis + capsule.radius_m * unit;
  const Eigen::Vector3f side = unit.unitOrthogonal(), other = unit.cross(side);
  SceneObject drum;
  for (int k = 0; k < sides; ++k) {
    const float angle = 2 * std::numbers::pi_v<float> * static_cast<float>(k) / static_cast<float>(sides);
    const Eigen::Vector3f radial = capsule.radius_m * (std::cos(angle) * side + std::sin(angle) * other);
    drum.mesh.vertices.push_back(start + radial);
    drum.mesh.vertices.push_back(end + radial);
  }
  drum.mesh.vertices.push_back(start);
  drum.mesh.vertices.push_back(end);
  const int bottom = 2 * sides, top = 2 * sides + 1;
  for (int k = 0; k < sides; ++k) {
    const int a = 2 * k, b = 2 * ((k + 1) % sides);
    drum.mesh.triangles.emplace_back(a, b, b + 1);
    drum.mesh.triangles.emplace_back(a, b + 1, a + 1);
    drum.mesh.triangles.emplace_back(bottom, b, a);
    drum.mesh.triangles.emplace_back(top, a + 1, b + 1);
  }
  drum.triangle_parts.assign(drum.mesh.triangles.size(), 0);
  drum.colour = colour;
  scene.objects.push_back(std::move(drum));
}

Eigen::Isometry3f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f forward = (target - eye).normalized();
  Eigen::Vector3f right = forward.cross(up);
  require(right.norm() > 1e-6f, ErrorCode::invalid_argument, "look_at: the up vector is parallel to the view");
  right.normalize();
  const Eigen::Vector3f down = forward.cross(right);  // image y grows downwards
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear().col(0) = right;
  pose.linear().col(1) = down;
  pose.linear().col(2) = forward;
  pose.translation() = eye;
  return pose;
}

}  // namespace weft::hw_emul
