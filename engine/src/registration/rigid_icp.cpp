// The rigid ICP loop: correspondences, then Umeyama's least-squares rigid motion (no scale) in double.
#include "weft/engine/registration/rigid_icp.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "weft/core/error.hpp"
#include "weft/kernels/icp.hpp"

namespace weft::engine {
namespace {

Eigen::Vector3f apply(const RigidTransform& t, const Eigen::Vector3f& v) { return t.rotation * v + t.translation; }

// The pairs (v_j, w_j) whose correspondence exists and is near enough, as 3×M matrices.
int gather_pairs(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& closest,
                 const RigidTransform& current, double max_distance, Eigen::Matrix3Xd& from, Eigen::Matrix3Xd& to) {
  from.resize(3, static_cast<Eigen::Index>(source.size()));
  to.resize(3, static_cast<Eigen::Index>(source.size()));
  int m = 0;
  for (std::size_t j = 0; j < source.size(); ++j) {
    if (closest[j].hasNaN() || source[j].hasNaN()) continue;
    if (!((apply(current, source[j]) - closest[j]).norm() <= max_distance)) continue;
    from.col(m) = source[j].cast<double>();
    to.col(m) = closest[j].cast<double>();
    ++m;
  }
  from.conservativeResize(3, m);
  to.conservativeResize(3, m);
  return m;
}

double rms(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& closest,
           const RigidTransform& t) {
  double sum = 0;
  int n = 0;
  for (std::size_t j = 0; j < source.size(); ++j) {
    if (closest[j].hasNaN() || source[j].hasNaN()) continue;
    sum += (apply(t, source[j]) - closest[j]).cast<double>().squaredNorm();
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double rotation_angle_between(const Eigen::Matrix3f& a, const Eigen::Matrix3f& b) {
  const Eigen::Matrix3d r = a.cast<double>() * b.cast<double>().transpose();
  return Eigen::AngleAxisd(r).angle();
}

IcpResult rigid_icp(const std::vector<Eigen::Vector3f>& source, const RigidTransform& initial,
                    const IcpOptions& options, const ClosestPointsFn& correspondences) {
  require(options.max_iterations >= 1, ErrorCode::invalid_argument, "ICP needs at least one iteration");
  require(
      options.min_rotation_change_rad >= 0 && options.min_translation_change_m >= 0 && options.max_correspondence_m > 0,
      ErrorCode::invalid_argument, "ICP thresholds must be non-negative and the correspondence limit positive");
  IcpResult result;
  result.transform = initial;
  std::vector<Eigen::Vector3f> closest;
  Eigen::Matrix3Xd from, to;
  while (result.iterations < options.max_iterations && !result.converged) {
    correspondences(result.transform, closest);
    const int m = gather_pairs(source, closest, result.transform, options.max_correspondence_m, from, to);
    require(m >= 3, ErrorCode::invalid_argument,
            "ICP has " + std::to_string(m) + " usable correspondences; a rigid motion needs at least 3");
    const Eigen::Matrix4d motion = Eigen::umeyama(from, to, false);  // absolute: source → correspondences
    RigidTransform next;
    next.rotation = motion.topLeftCorner<3, 3>().cast<float>();
    next.translation = motion.topRightCorner<3, 1>().cast<float>();
    const double turned = rotation_angle_between(next.rotation, result.transform.rotation);
    const double moved = (next.translation - result.transform.translation).cast<double>().norm();
    result.converged = turned < options.min_rotation_change_rad && moved < options.min_translation_change_m;
    result.transform = next;
    result.correspondences = m;
    ++result.iterations;
  }
  correspondences(result.transform, closest);
  result.rms_m = rms(source, closest, result.transform);
  return result;
}

IcpResult rigid_icp(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& initial, const IcpOptions& options, const ExecutionContext& ctx) {
  icp::Correspondences c;
  return rigid_icp(source, initial, options, [&](const RigidTransform& t, std::vector<Eigen::Vector3f>& closest) {
    icp::correspond(field, source, t, c, ctx);
    closest.swap(c.closest);
  });
}

IcpResult rigid_icp(const ExactClosestPoints& target, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& initial, const IcpOptions& options, int threads) {
  std::vector<Eigen::Vector3f> moved(source.size());
  return rigid_icp(source, initial, options, [&](const RigidTransform& t, std::vector<Eigen::Vector3f>& closest) {
    for (std::size_t j = 0; j < source.size(); ++j) moved[j] = apply(t, source[j]);
    closest = target.closest(moved, threads);
  });
}

}  // namespace weft::engine
