// Grid placement and validation of distance fields.
#include "weft/core/distance_field.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "weft/core/error.hpp"

namespace weft {

GridSpec grid_around(const TriangleMesh& mesh, int resolution, float padding_m) {
  require(resolution >= 2, ErrorCode::invalid_argument,
          "a distance-field grid needs at least 2 points per axis, not " + std::to_string(resolution));
  require(std::isfinite(padding_m) && padding_m >= 0, ErrorCode::invalid_argument,
          "distance-field padding must be finite and non-negative, not " + std::to_string(padding_m));
  require(!mesh.vertices.empty(), ErrorCode::invalid_argument, "a distance field around a mesh without vertices");
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f high = -low;
  for (const Eigen::Vector3f& v : mesh.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  low.array() -= padding_m;
  high.array() += padding_m;
  // A mesh that is one point with no padding still gets a grid of positive size.
  const float side = std::max((high - low).maxCoeff(), 1e-6f);
  GridSpec spec;
  spec.nx = spec.ny = spec.nz = resolution;
  spec.spacing_m = side / static_cast<float>(resolution - 1);
  spec.inverse_spacing = 1.0f / spec.spacing_m;
  // Centre the cube on the box, so the padding is at least padding_m on every side.
  spec.origin = 0.5f * (low + high) - Eigen::Vector3f::Constant(0.5f * side);
  return spec;
}

DistanceField::DistanceField(const GridSpec& spec)
    : grid(spec),
      closest_x(spec.point_count()),
      closest_y(spec.point_count()),
      closest_z(spec.point_count()),
      distance_m(spec.point_count()) {}

void validate(const DistanceField& field, const char* what) {
  const GridSpec& g = field.grid;
  require(g.nx >= 2 && g.ny >= 2 && g.nz >= 2, ErrorCode::invalid_argument,
          std::string(what) + ": grid of " + std::to_string(g.nx) + "x" + std::to_string(g.ny) + "x" +
              std::to_string(g.nz) + " points; every axis needs at least 2");
  require(std::isfinite(g.spacing_m) && g.spacing_m > 0 && g.inverse_spacing == 1.0f / g.spacing_m,
          ErrorCode::invalid_argument,
          std::string(what) + ": grid spacing " + std::to_string(g.spacing_m) +
              " is not positive and finite with its inverse stored");
  require(g.origin.allFinite(), ErrorCode::invalid_argument, std::string(what) + ": grid origin is not finite");
  const std::size_t n = g.point_count();
  require(
      field.closest_x.size() == n && field.closest_y.size() == n && field.closest_z.size() == n &&
          field.distance_m.size() == n,
      ErrorCode::size_mismatch,
      std::string(what) + ": closest-point planes do not hold one value per grid point (" + std::to_string(n) + ")");
}

}  // namespace weft
