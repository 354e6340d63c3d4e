// The normal of a seen surface around a point (surface_normal.hpp).
#include "weft/engine/perception/surface_normal.hpp"

#include <Eigen/Eigenvalues>

namespace weft::engine {

std::optional<Eigen::Vector3f> surface_normal_near(const std::vector<Eigen::Vector3f>& points,
                                                   const Eigen::Vector3f& at, float radius_m, int min_points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> near;
  for (const Eigen::Vector3f& p : points) {
    if ((p - at).norm() <= radius_m) near.push_back(p.cast<double>()), mean += p.cast<double>();
  }
  if (static_cast<int>(near.size()) < min_points) return std::nullopt;
  mean /= static_cast<double>(near.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : near) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  // Collinear points: the two least axes are alike and the normal is not defined.
  if (eigen.eigenvalues()(1) < 1e-3 * eigen.eigenvalues()(2)) return std::nullopt;
  return Eigen::Vector3f(eigen.eigenvectors().col(0).cast<float>());
}

}  // namespace weft::engine
