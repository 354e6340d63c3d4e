// Embree ray casting into a Scene's meshes: what the RGB-D camera and the IR range sensor both measure with.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>

#include "weft/hw_emul/scene.hpp"

namespace weft::hw_emul {

struct RayHit {
  bool found = false;
  float t = 0;                        // ray parameter: distance in units of the direction's length
  unsigned object = 0, triangle = 0;  // index into Scene::objects, and the triangle within it
  // Barycentric coordinates of the hit within the triangle (weights of its 2nd and 3rd vertex). On a smooth
  // object the hit lies on the limit surface over that triangle; u, v are then where in the triangle's
  // parameter domain it lies, which is close to, not exactly, the foot of the hit on the flat triangle.
  float u = 0, v = 0;
  Eigen::Vector3f normal{0, 0, 0};  // unit geometric normal (either side)
};

class RayCaster {
 public:
  // Builds the BVH over the scene's objects (ids follow object order): a smooth object (SceneObject::smooth)
  // as Embree's Catmull–Clark subdivision surface over its triangles, tessellated at a fixed rate of 8
  // quads per edge; the others as their triangles. Throws weft::Error for invalid meshes or when Embree
  // cannot start.
  explicit RayCaster(const Scene& scene);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // The first surface along origin + t·direction with 0 ≤ t ≤ max_t. Thread-safe.
  RayHit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
              float max_t = std::numeric_limits<float>::infinity()) const;
  // Whether anything lies strictly between the two points (the surface `from` sits on excepted).
  bool occluded(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace weft::hw_emul
