// The shared ICP workload and PCL's ICP as weft's peer.
#include "weft/harness/bench/icp_registration_case.hpp"

// GCC 12 reports -Warray-bounds inside PCL's SVD estimation, whose SSE loads read a 16-byte vector from
// an Eigen::Vector3f it padded itself; silenced for PCL's headers only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#pragma GCC diagnostic pop

#include "weft/harness/check/icp_cases.hpp"

namespace weft::harness {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Eigen::Vector3f& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return cloud;
}

}  // namespace

IcpRegistrationCase icp_registration_case(std::uint64_t seed, double angle_rad, double offset_m) {
  IcpRegistrationCase w;
  w.target = bumpy_blob(100, 100, seed);
  CaseRandom random(seed + 1);
  w.motion = random_motion(random, angle_rad, offset_m);
  for (const Eigen::Vector3f& v : bumpy_blob(99, 101, seed).vertices)
    w.source.push_back(w.motion.rotation * v + w.motion.translation);
  return w;
}

RigidTransform pcl_icp(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& target,
                       int iterations, double max_correspondence_m) {
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputSource(to_pcl(source));
  icp.setInputTarget(to_pcl(target));
  icp.setMaximumIterations(iterations);
  icp.setMaxCorrespondenceDistance(max_correspondence_m);
  icp.setTransformationEpsilon(0);
  icp.setTransformationRotationEpsilon(1.0);  // cos of the angle: never reached, so no early stop
  icp.setEuclideanFitnessEpsilon(0);
  icp.getConvergeCriteria()->setRelativeMSE(0);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned);
  const Eigen::Matrix4f m = icp.getFinalTransformation();
  return {m.topLeftCorner<3, 3>(), m.topRightCorner<3, 1>()};
}

}  // namespace weft::harness
