// The table plane against PCL's SACSegmentation (RANSAC, SACMODEL_PLANE, the same inlier distance) on the
// real CloPeMa frame (a polo shirt on a table; the generated frame when the file is absent): the same
// plane within 1° and 5 mm, and nearly the same inliers.
#include <gtest/gtest.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <numbers>

#include "weft/core/camera.hpp"
#include "weft/engine/perception/table_plane.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/io/pcl_convert.hpp"

namespace weft::engine {
namespace {

TEST(TablePlanePcl, SamePlaneAsSacSegmentation) {
  const harness::DepthInput input = harness::load_depth_input("", 0, 0, 1);
  const OrganizedCloud cloud = backproject(input.depth.view(), CameraIntrinsics{}, 0.001);
  const TablePlane weft_plane = fit_table_plane(cloud);

  pcl::PointCloud<pcl::PointXYZ>::Ptr pcl_cloud(new pcl::PointCloud<pcl::PointXYZ>(io::to_pcl(cloud)));
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(TablePlaneParams{}.inlier_distance_m);
  sac.setMaxIterations(1000);
  sac.setInputCloud(pcl_cloud);
  pcl::ModelCoefficients coefficients;
  pcl::PointIndices inliers;
  sac.segment(inliers, coefficients);
  ASSERT_EQ(coefficients.values.size(), 4u) << input.description;

  // PCL's plane may face either way; weft's faces the camera.
  const float sign = coefficients.values[3] < 0 ? -1.0f : 1.0f;
  const double dot = sign * (coefficients.values[0] * weft_plane.nx + coefficients.values[1] * weft_plane.ny +
                             coefficients.values[2] * weft_plane.nz);
  EXPECT_GT(dot, std::cos(1.0 * std::numbers::pi / 180.0)) << input.description;
  EXPECT_NEAR(sign * coefficients.values[3], weft_plane.d, 0.005);
  const double inlier_ratio = static_cast<double>(weft_plane.inliers) / static_cast<double>(inliers.indices.size());
  EXPECT_NEAR(inlier_ratio, 1.0, 0.05) << weft_plane.inliers << " against PCL's " << inliers.indices.size();
}

}  // namespace
}  // namespace weft::engine
