// Reference correspondence step (seed 003 §IV-A): transform, locate the grid cell, keep the nearest of the
// eight closest points stored at its corners and project onto its tangent plane, literally as
// kernels/include/weft/kernels/icp.hpp states.
#include "weft/reference/icp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::reference {
namespace {

// ((r0·vx + r1·vy) + r2·vz) + t, in this order.
Eigen::Vector3f transformed(const RigidTransform& transform, const Eigen::Vector3f& v) {
  Eigen::Vector3f p;
  for (int r = 0; r < 3; ++r) {
    const Eigen::Matrix3f& m = transform.rotation;
    p[r] = ((m(r, 0) * v.x() + m(r, 1) * v.y()) + m(r, 2) * v.z()) + transform.translation[r];
  }
  return p;
}

// The lower corner of the cell holding coordinate `p` along one axis of `n` points.
int cell(float p, float origin, float inverse_spacing, int n) {
  const float u = std::clamp((p - origin) * inverse_spacing, 0.0f, static_cast<float>(n - 2));
  return static_cast<int>(u);
}

// q's tangent plane has the normal of grid point − q; p's foot on it is the closest point (icp.hpp).
void project_on_tangent_plane(const Eigen::Vector3f& p, const Eigen::Vector3f& q, const Eigen::Vector3f& grid_point,
                              float squared_distance, float min_normal_squared, Eigen::Vector3f& closest,
                              float& distance) {
  const float ex = grid_point.x() - q.x(), ey = grid_point.y() - q.y(), ez = grid_point.z() - q.z();
  const float l2 = (ex * ex + ey * ey) + ez * ez;
  if (!(l2 > min_normal_squared)) {
    closest = q;
    distance = std::sqrt(squared_distance);
    return;
  }
  const float l = std::sqrt(l2);
  const float nx = ex / l, ny = ey / l, nz = ez / l;
  const float s = ((p.x() - q.x()) * nx + (p.y() - q.y()) * ny) + (p.z() - q.z()) * nz;
  closest = Eigen::Vector3f(p.x() - s * nx, p.y() - s * ny, p.z() - s * nz);
  distance = std::abs(s);
}

}  // namespace

void icp_correspond(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& transform, std::int32_t* grid_point, Eigen::Vector3f* closest,
                    float* distance_m) {
  const GridSpec& g = field.grid;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t j = 0; j < source.size(); ++j) {
    const Eigen::Vector3f p = transformed(transform, source[j]);
    if (std::isnan(p.x()) || std::isnan(p.y()) || std::isnan(p.z())) {
      grid_point[j] = -1;
      closest[j] = Eigen::Vector3f::Constant(nan);
      distance_m[j] = nan;
      continue;
    }
    const int cx = cell(p.x(), g.origin.x(), g.inverse_spacing, g.nx);
    const int cy = cell(p.y(), g.origin.y(), g.inverse_spacing, g.ny);
    const int cz = cell(p.z(), g.origin.z(), g.inverse_spacing, g.nz);
    float best = 0;
    int chosen_corner = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const std::size_t i = g.index(cx + (corner & 1), cy + ((corner >> 1) & 1), cz + (corner >> 2));
      const float ex = p.x() - field.closest_x[i], ey = p.y() - field.closest_y[i], ez = p.z() - field.closest_z[i];
      const float d2 = (ex * ex + ey * ey) + ez * ez;
      if (corner == 0 || d2 < best) {
        best = d2;
        chosen_corner = corner;
      }
    }
    const int ix = cx + (chosen_corner & 1), iy = cy + ((chosen_corner >> 1) & 1), iz = cz + (chosen_corner >> 2);
    const std::size_t chosen = g.index(ix, iy, iz);
    grid_point[j] = static_cast<std::int32_t>(chosen);
    const Eigen::Vector3f q = field.closest(chosen);
    const Eigen::Vector3f at(g.origin.x() + g.spacing_m * static_cast<float>(ix),
                             g.origin.y() + g.spacing_m * static_cast<float>(iy),
                             g.origin.z() + g.spacing_m * static_cast<float>(iz));
    project_on_tangent_plane(p, q, at, best, g.min_normal_squared(), closest[j], distance_m[j]);
  }
}

}  // namespace weft::reference
