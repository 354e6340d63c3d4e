// The distance field of seed 003 §IV-A: a regular grid around a target mesh that stores, at every grid
// point, the closest point on the mesh and its distance, so that ICP's closest-point query costs O(1).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "weft/core/mesh.hpp"

namespace weft {

// Grid point (x, y, z) sits at origin + spacing·(x, y, z), 0 ≤ x < nx, …; its linear index is (z·ny + y)·nx + x.
struct GridSpec {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // metres
  float spacing_m = 0;
  float inverse_spacing = 0;  // 1 / spacing_m as stored: the correspondence step multiplies by it
  int nx = 0, ny = 0, nz = 0;

  std::size_t point_count() const { return static_cast<std::size_t>(nx) * ny * nz; }
  std::size_t index(int x, int y, int z) const { return (static_cast<std::size_t>(z) * ny + y) * nx + x; }
  // (spacing / 1024)²: a grid point nearer than this to its closest point counts as on the surface.
  float min_normal_squared() const {
    const float length = spacing_m * (1.0f / 1024.0f);
    return length * length;
  }
  Eigen::Vector3f position(int x, int y, int z) const {
    return origin + spacing_m * Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  }
};

// A cubic grid of `resolution`³ points around the mesh's bounding box grown by `padding_m` on every side;
// the spacing follows from the longest side. Throws weft::Error for resolution < 2, a negative or non-finite
// padding, or a mesh without vertices.
GridSpec grid_around(const TriangleMesh& mesh, int resolution, float padding_m);

// Closest points as three planes (structure of arrays, for vector gathers) and their distances.
struct DistanceField {
  GridSpec grid;
  std::vector<float> closest_x, closest_y, closest_z;  // metres, one per grid point
  std::vector<float> distance_m;                       // |grid point − closest point|

  explicit DistanceField(const GridSpec& spec = {});
  Eigen::Vector3f closest(std::size_t i) const { return {closest_x[i], closest_y[i], closest_z[i]}; }
};

// Checks the grid has at least 2 points per axis, a positive finite spacing with its stored inverse, and
// planes of the right size; throws weft::Error(invalid_argument) naming `what` otherwise.
void validate(const DistanceField& field, const char* what);

}  // namespace weft
