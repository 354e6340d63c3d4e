// RANSAC table plane and the height map above it (see the header).
#include "weft/engine/perception/table_plane.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

// splitmix64: a tiny seeded generator whose sequence is the same with every standard library.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
};

// The subsampled grid that scores hypotheses (valid points only).
std::vector<Eigen::Vector3f> sparse_points(const OrganizedCloud& cloud, int stride) {
  std::vector<Eigen::Vector3f> sparse;
  for (int v = 0; v < cloud.height(); v += stride) {
    for (int u = 0; u < cloud.width(); u += stride) {
      if (cloud.valid(u, v)) sparse.emplace_back(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v));
    }
  }
  return sparse;
}

// Calls visit(point) for every valid point of the cloud in raster order. The refinement walks the cloud
// itself: a copy of every point (3.7 MB for 640×480, page-faulted afresh per frame) cost more than RANSAC.
template <class Visit>
void for_each_valid(const OrganizedCloud& cloud, Visit visit) {
  for (int v = 0; v < cloud.height(); ++v) {
    const float* xs = cloud.x.view().row(v);
    const float* ys = cloud.y.view().row(v);
    const float* zs = cloud.z.view().row(v);
    for (int u = 0; u < cloud.width(); ++u) {
      if (std::isfinite(zs[u])) visit(Eigen::Vector3f(xs[u], ys[u], zs[u]));
    }
  }
}

// The plane through three points, oriented towards the camera; false when they are (nearly) collinear.
bool plane_through(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, TablePlane& plane) {
  Eigen::Vector3f n = (b - a).cross(c - a);
  const float norm = n.norm();
  if (!(norm > 1e-9f)) return false;
  n /= norm;
  float d = -n.dot(a);
  if (d < 0) {
    n = -n;
    d = -d;
  }
  plane = {n.x(), n.y(), n.z(), d, 0};
  return true;
}

int count_inliers(const std::vector<Eigen::Vector3f>& points, const TablePlane& plane, float threshold) {
  int count = 0;
  for (const Eigen::Vector3f& p : points) count += std::fabs(plane.distance(p.x(), p.y(), p.z())) <= threshold ? 1 : 0;
  return count;
}

// Least squares over the inliers of the whole cloud: the normal is the covariance's smallest eigenvector.
TablePlane refine(const OrganizedCloud& cloud, const TablePlane& guess, float threshold) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int count = 0;
  for_each_valid(cloud, [&](const Eigen::Vector3f& p) {
    if (std::fabs(guess.distance(p.x(), p.y(), p.z())) > threshold) return;
    mean += p.cast<double>();
    ++count;
  });
  if (count < 3) return guess;
  mean /= count;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for_each_valid(cloud, [&](const Eigen::Vector3f& p) {
    if (std::fabs(guess.distance(p.x(), p.y(), p.z())) > threshold) return;
    const Eigen::Vector3d q = p.cast<double>() - mean;
    covariance += q * q.transpose();
  });
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d n = solver.eigenvectors().col(0);
  double d = -n.dot(mean);
  if (d < 0) {
    n = -n;
    d = -d;
  }
  TablePlane plane{static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()),
                   static_cast<float>(d), 0};
  for_each_valid(cloud, [&](const Eigen::Vector3f& p) {
    plane.inliers += std::fabs(plane.distance(p.x(), p.y(), p.z())) <= threshold ? 1 : 0;
  });
  return plane;
}

}  // namespace

TablePlane fit_table_plane(const OrganizedCloud& cloud, const TablePlaneParams& params) {
  require(params.inlier_distance_m > 0 && params.iterations > 0 && params.sample_stride > 0,
          ErrorCode::invalid_argument, "table plane RANSAC needs a positive threshold, iterations and stride");
  const std::vector<Eigen::Vector3f> sparse = sparse_points(cloud, params.sample_stride);
  require(sparse.size() >= 3, ErrorCode::invalid_argument,
          "table plane RANSAC needs at least 3 valid points, the cloud has " + std::to_string(sparse.size()) +
              " on its sampling grid");
  SplitMix random{params.seed};
  TablePlane best;
  int best_count = -1;
  for (int i = 0; i < params.iterations; ++i) {
    const std::size_t n = sparse.size();
    TablePlane hypothesis;
    if (!plane_through(sparse[random.below(n)], sparse[random.below(n)], sparse[random.below(n)], hypothesis)) {
      continue;
    }
    const int count = count_inliers(sparse, hypothesis, params.inlier_distance_m);
    if (count > best_count) {
      best = hypothesis;
      best_count = count;
    }
  }
  require(best_count >= 0, ErrorCode::invalid_argument, "table plane RANSAC found only collinear samples");
  return refine(cloud, best, params.inlier_distance_m);
}

Image<float> height_map(const OrganizedCloud& cloud, const TablePlane& plane) {
  Image<float> height(cloud.width(), cloud.height(), 1, std::nanf(""));
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) {
      if (cloud.valid(u, v)) height.at(u, v) = plane.distance(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v));
    }
  }
  return height;
}

}  // namespace weft::engine
