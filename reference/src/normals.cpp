// Reference surface normals: each window summed directly in double around its centre point, and the 3×3
// eigenproblem solved by Eigen — slow and obviously correct, the spec the integral-image backends follow.
#include "weft/reference/normals.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace weft::reference {
namespace {

constexpr float nan_f = std::numeric_limits<float>::quiet_NaN();
constexpr std::int32_t axis_step = normals::chamfer_axis_step;
constexpr std::int32_t diagonal_step = normals::chamfer_diagonal_step;

// PCL's depth-dependent jump threshold, evaluated in float in this order by every backend.
bool depth_jump(float z, float z_neighbour, float factor) {
  if (!std::isfinite(z) || !std::isfinite(z_neighbour)) return true;
  return std::fabs(z - z_neighbour) > factor * (std::fabs(z) + 1.0f) * 2.0f;
}

// Step 1: missing pixels and both pixels of every 4-neighbour pair with a depth jump are edges.
std::vector<bool> depth_change_edges(const Image<float>& z, float factor) {
  const int w = z.width();
  const int h = z.height();
  std::vector<bool> edge(static_cast<std::size_t>(w) * h, false);
  const auto at = [w](int u, int v) { return static_cast<std::size_t>(v) * w + u; };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (!std::isfinite(z.at(u, v))) edge[at(u, v)] = true;
      if (u + 1 < w && depth_jump(z.at(u, v), z.at(u + 1, v), factor)) edge[at(u, v)] = edge[at(u + 1, v)] = true;
      if (v + 1 < h && depth_jump(z.at(u, v), z.at(u, v + 1), factor)) edge[at(u, v)] = edge[at(u, v + 1)] = true;
    }
  }
  return edge;
}

// Step 2: the classic two-pass chamfer transform, neighbours outside the image ignored.
Image<std::int32_t> chamfer_tenths(const std::vector<bool>& edge, int w, int h) {
  const std::int32_t far = axis_step * (w + h);
  Image<std::int32_t> d(w, h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) d.at(u, v) = edge[static_cast<std::size_t>(v) * w + u] ? 0 : far;
  }
  const auto relax = [&](int u, int v, int du, int dv, std::int32_t step) {
    const int nu = u + du;
    const int nv = v + dv;
    if (nu < 0 || nu >= w || nv < 0 || nv >= h) return;
    d.at(u, v) = std::min(d.at(u, v), d.at(nu, nv) + step);
  };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      relax(u, v, -1, -1, diagonal_step);
      relax(u, v, 0, -1, axis_step);
      relax(u, v, 1, -1, diagonal_step);
      relax(u, v, -1, 0, axis_step);
    }
  }
  for (int v = h - 1; v >= 0; --v) {
    for (int u = w - 1; u >= 0; --u) {
      relax(u, v, 1, 1, diagonal_step);
      relax(u, v, 0, 1, axis_step);
      relax(u, v, -1, 1, diagonal_step);
      relax(u, v, 1, 0, axis_step);
    }
  }
  return d;
}

Eigen::Vector3d point(const OrganizedCloud& c, int u, int v) { return {c.x.at(u, v), c.y.at(u, v), c.z.at(u, v)}; }

void store(ImageView<float> out, int u, int v, const Eigen::Vector3d& n, float curvature) {
  out.at(u, v, 0) = static_cast<float>(n.x());
  out.at(u, v, 1) = static_cast<float>(n.y());
  out.at(u, v, 2) = static_cast<float>(n.z());
  out.at(u, v, 3) = curvature;
}

void store_none(ImageView<float> out, int u, int v) {
  for (int p = 0; p < normals::normal_planes; ++p) out.at(u, v, p) = nan_f;
}

// Viewpoint at the origin: the normal must not point away from the camera, (0 − p)·n ≥ 0.
Eigen::Vector3d towards_camera(const Eigen::Vector3d& n, const Eigen::Vector3d& p) {
  return p.dot(n) > 0.0 ? Eigen::Vector3d(-n) : n;
}

// Step 4a: the window's scatter matrix around its centre point c, C = S2 − S1·S1ᵀ/n with d = q − c.
void covariance_normal(const OrganizedCloud& c, int u, int v, int side, ImageView<float> out) {
  const Eigen::Vector3d centre = point(c, u, v);
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
  const int u0 = u - side / 2;
  const int v0 = v - side / 2;
  for (int qv = v0; qv < v0 + side; ++qv) {
    for (int qu = u0; qu < u0 + side; ++qu) {
      const Eigen::Vector3d d = point(c, qu, qv) - centre;
      s1 += d;
      s2 += d * d.transpose();
    }
  }
  const Eigen::Matrix3d cov = s2 - s1 * s1.transpose() / static_cast<double>(side * side);
  const double trace = cov.trace();
  if (!(trace > 0.0)) return store_none(out, u, v);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  const double lambda0 = std::max(solver.eigenvalues()(0), 0.0);
  store(out, u, v, towards_camera(solver.eigenvectors().col(0), centre), static_cast<float>(lambda0 / trace));
}

// Step 4b: the summed central differences of the window, n = G_y × G_x.
void gradient_normal(const OrganizedCloud& c, int u, int v, int side, ImageView<float> out) {
  Eigen::Vector3d gx = Eigen::Vector3d::Zero();
  Eigen::Vector3d gy = Eigen::Vector3d::Zero();
  const int u0 = u - side / 2;
  const int v0 = v - side / 2;
  for (int qv = v0; qv < v0 + side; ++qv) {
    for (int qu = u0; qu < u0 + side; ++qu) {
      gx += point(c, qu + 1, qv) - point(c, qu - 1, qv);
      gy += point(c, qu, qv + 1) - point(c, qu, qv - 1);
    }
  }
  const Eigen::Vector3d n = gy.cross(gx);
  const double length = n.norm();
  if (!(length > 0.0)) return store_none(out, u, v);
  store(out, u, v, towards_camera(n / length, point(c, u, v)), nan_f);
}

}  // namespace

Image<std::int32_t> normal_window_sides(const OrganizedCloud& cloud, const normals::NormalParams& params) {
  const int w = cloud.width();
  const int h = cloud.height();
  const Image<std::int32_t> distance =
      chamfer_tenths(depth_change_edges(cloud.z, params.max_depth_change_factor), w, h);
  Image<std::int32_t> sides(w, h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      sides.at(u, v) = normals::window_side(cloud.z.at(u, v), distance.at(u, v), params, u, v, w, h);
    }
  }
  return sides;
}

void normals(const OrganizedCloud& cloud, const normals::NormalParams& params, ImageView<float> out) {
  const Image<std::int32_t> sides = normal_window_sides(cloud, params);
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) {
      const int side = sides.at(u, v);
      if (side == 0) {
        store_none(out, u, v);
      } else if (params.method == normals::Method::covariance) {
        covariance_normal(cloud, u, v, side, out);
      } else {
        gradient_normal(cloud, u, v, side, out);
      }
    }
  }
}

}  // namespace weft::reference
