// A scene for the emulated camera: meshes in the world frame (x, y on the table, z up), each with its
// garment id and part labels, the garments' landmarks, and where the camera is.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/core/mesh.hpp"
#include "weft/hw_emul/capsule.hpp"
#include "weft/hw_emul/garment.hpp"

namespace weft::hw_emul {

struct SceneObject {
  TriangleMesh mesh;                         // world frame, metres
  std::vector<std::uint8_t> triangle_parts;  // GarmentPart per triangle, 0 for props and the table
  int garment_id = 0;                        // 1.. for garments, 0 for the table and props
  Eigen::Vector3f colour{0.5f, 0.5f, 0.5f};
  int stripe_count = 0;
  // Cast as the smooth Catmull–Clark limit surface of the mesh instead of its flat triangles (ray_caster.hpp):
  // real cloth has no 2 cm facets. Props keep their flat faces.
  bool smooth = false;
};

struct Scene {
  std::string name;
  std::vector<SceneObject> objects;
  std::vector<GarmentType> garment_types;            // garment_id − 1 → type
  std::map<std::string, Eigen::Vector3f> landmarks;  // "garment1/left_shoulder" → world point
  CameraIntrinsics camera;
  Eigen::Isometry3f camera_to_world = Eigen::Isometry3f::Identity();  // camera frame: x right, y down, z forward
};

// Adds a garment, moved by `pose` from its own frame into the world; returns its garment id.
int add_garment(Scene& scene, const Garment& garment, const Eigen::Isometry3f& pose);
// Marks every garment of the scene smooth (SceneObject::smooth); the table and props stay faceted.
void smooth_garments(Scene& scene);
// Adds a table top: a thin box whose upper face is the plane z = 0.
void add_table(Scene& scene, float size_x_m, float size_y_m);
// Adds an axis-aligned box prop (e.g. a gripper jaw) with the given centre and half sizes.
void add_box(Scene& scene, const Eigen::Vector3f& centre, const Eigen::Vector3f& half_size,
             const Eigen::Vector3f& colour);

// Adds a capsule prop (a hook, a pole, a brush) as a closed cylinder of `sides` faces; the round ends are
// left flat, which is within a radius of the capsule the cloth collides with.
void add_capsule(Scene& scene, const Capsule& capsule, const Eigen::Vector3f& colour, int sides = 16);

// A camera at `eye` looking at `target`, with image "up" as close to `up` as the view allows.
Eigen::Isometry3f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up);

}  // namespace weft::hw_emul
