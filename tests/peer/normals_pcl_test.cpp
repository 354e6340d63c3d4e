// Peer check: weft's normals against pcl::IntegralImageNormalEstimation<PointXYZ, Normal> (PCL 1.13, both
// methods, its default smoothing 10 and depth change factor 0.02) on real Kinect frames and a synthetic
// wrinkled cloth. Frames: PCL's grabber test frame (.pcd), two more PCL test clouds, the TUM desk depth
// (value/5000 m) and the CloPeMa wrinkled polo (mm), back-projected with f = 525 (data/README.md).
//
// Required: angle < 1° on ≥ 99 % of the pixels valid in both, and the same validity mask outside PCL's
// border band. PCL blanks every pixel closer than ⌊smoothing⌋ = 10 px to the image border
// (BORDER_POLICY_IGNORE), where weft keeps every normal whose window fits; inside that band PCL's distance
// map also reads across row ends (issues #3269/#3307) and skips the last row's and column's depth tests, so
// the band is excluded from the mask comparison and reported only.
//
// PCL's covariance method rounds its uncentred second-order sums S2 = Σ q·qᵀ to float and subtracts
// c·cᵀ/n in float, an error of about 2ε·Σ|q|² in C, which by Davis–Kahan turns its normal by up to
// 2ε·Σ|q|²/(λ1 − λ0). On far, small windows that alone exceeds 1° (about 1.3 % of the pixels of the
// 2–4 m five_people frame). The 99 % rule therefore skips the pixels where PCL's own rounding bound is
// above 1° (weft keeps double sums of centred coordinates); they are counted and reported, and over all
// pixels valid in both ≥ 98 % must still agree within 1°.
#include <gtest/gtest.h>

#include <pcl/features/integral_image_normal.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "weft/core/camera.hpp"
#include "weft/harness/check/normal_cases.hpp"
#include "weft/io/image_io.hpp"
#include "weft/io/pcd_io.hpp"
#include "weft/io/pcl_convert.hpp"
#include "weft/kernels/normals.hpp"
#include "weft/reference/normals.hpp"

namespace weft {
namespace {

constexpr int border_band = 10;  // ⌊normal_smoothing_size⌋

struct Agreement {
  long both_valid = 0;
  long within_one_degree = 0;
  long mask_mismatch_inside = 0;
  long weft_only_in_band = 0;
  long pcl_ill_conditioned = 0;
  long all_both_valid = 0;  // including the pixels PCL's rounding bound excludes
  long all_within_one_degree = 0;
};

// PCL's float-rounding bound on its covariance normal at (u, v): 2ε·Σ|q|²/(λ1 − λ0) over the window.
double pcl_rounding_bound(const OrganizedCloud& c, int u, int v, int side) {
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
  double squared = 0.0;
  for (int qv = v - side / 2; qv < v - side / 2 + side; ++qv) {
    for (int qu = u - side / 2; qu < u - side / 2 + side; ++qu) {
      const Eigen::Vector3d q(c.x.at(qu, qv), c.y.at(qu, qv), c.z.at(qu, qv));
      s1 += q;
      s2 += q * q.transpose();
      squared += q.squaredNorm();
    }
  }
  const Eigen::Matrix3d cov = s2 - s1 * s1.transpose() / double(side * side);
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues();
  return 2.0 * 0x1.0p-24 * squared / std::max(l(1) - l(0), 1e-300);
}

pcl::PointCloud<pcl::Normal> pcl_normals(const OrganizedCloud& cloud, normals::Method method) {
  const pcl::PointCloud<pcl::PointXYZ>::Ptr input(new pcl::PointCloud<pcl::PointXYZ>(io::to_pcl(cloud)));
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setNormalEstimationMethod(method == normals::Method::covariance ? estimation.COVARIANCE_MATRIX
                                                                             : estimation.AVERAGE_3D_GRADIENT);
  estimation.setMaxDepthChangeFactor(0.02f);
  estimation.setNormalSmoothingSize(10.0f);
  estimation.setInputCloud(input);
  pcl::PointCloud<pcl::Normal> out;
  estimation.compute(out);
  return out;
}

Agreement compare(const OrganizedCloud& cloud, normals::Method method) {
  normals::NormalParams params;
  params.method = method;
  const Image<float> ours = normals::compute(cloud, params);
  const pcl::PointCloud<pcl::Normal> theirs = pcl_normals(cloud, method);
  const Image<std::int32_t> sides = reference::normal_window_sides(cloud, params);
  const double one_degree = std::numbers::pi / 180.0;
  Agreement a;
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) {
      const pcl::Normal& n = theirs.at(u, v);
      const bool pcl_valid = std::isfinite(n.normal_x);
      const bool weft_valid = std::isfinite(ours.at(u, v, 0));
      const bool in_band =
          u < border_band || v < border_band || u >= cloud.width() - border_band || v >= cloud.height() - border_band;
      if (in_band)
        a.weft_only_in_band += weft_valid && !pcl_valid;
      else
        a.mask_mismatch_inside += pcl_valid != weft_valid;
      if (!pcl_valid || !weft_valid) continue;
      const double dot = double(n.normal_x) * ours.at(u, v, 0) + double(n.normal_y) * ours.at(u, v, 1) +
                         double(n.normal_z) * ours.at(u, v, 2);
      ++a.all_both_valid;
      a.all_within_one_degree += dot > std::cos(one_degree);
      if (method == normals::Method::covariance && pcl_rounding_bound(cloud, u, v, sides.at(u, v)) > one_degree) {
        ++a.pcl_ill_conditioned;
        continue;
      }
      ++a.both_valid;
      a.within_one_degree += dot > std::cos(one_degree);
    }
  }
  return a;
}

void expect_agreement(const OrganizedCloud& cloud, const std::string& what) {
  for (const normals::Method m : {normals::Method::covariance, normals::Method::average_3d_gradient}) {
    const Agreement a = compare(cloud, m);
    const std::string label = what + (m == normals::Method::covariance ? " covariance" : " average_3d_gradient");
    ASSERT_GT(a.both_valid, 1000) << label;
    EXPECT_GE(double(a.within_one_degree), 0.99 * double(a.both_valid))
        << label << ": " << a.within_one_degree << " of " << a.both_valid << " within 1°";
    EXPECT_EQ(a.mask_mismatch_inside, 0) << label;
    // Unconditionally, PCL's rounding included: measured 98.55 % (five_people) to 100 %.
    EXPECT_GE(double(a.all_within_one_degree), 0.98 * double(a.all_both_valid))
        << label << ": " << a.all_within_one_degree << " of " << a.all_both_valid << " within 1° overall";
    testing::Test::RecordProperty(label + " within 1°",
                                  std::to_string(a.within_one_degree) + "/" + std::to_string(a.both_valid));
    testing::Test::RecordProperty(label + " weft-only normals in PCL's border band",
                                  std::to_string(a.weft_only_in_band));
    testing::Test::RecordProperty(label + " excluded, PCL's rounding bound > 1°",
                                  std::to_string(a.pcl_ill_conditioned));
    std::printf(
        "%s: %ld of %ld within 1° (%ld of %ld overall; %ld excluded by PCL's rounding bound), %ld weft-only "
        "normals in the border band\n",
        label.c_str(), a.within_one_degree, a.both_valid, a.all_within_one_degree, a.all_both_valid,
        a.pcl_ill_conditioned, a.weft_only_in_band);
  }
}

OrganizedCloud depth_frame(const std::string& path, double scale_m, double cx, double cy) {
  const Image<std::uint16_t> depth = io::read_depth(path);
  CameraIntrinsics camera;
  camera.cx = cx;
  camera.cy = cy;
  camera.width = depth.width();
  camera.height = depth.height();
  return backproject(depth.view(), camera, scale_m);
}

const std::string data = WEFT_TEST_DATA_DIR;

TEST(NormalsPeerPCL, GrabberFrame) {
  expect_agreement(io::read_pcd(data + "/pcl/grabber_sequences/frame_20121214T142255.814212.pcd"), "grabber");
}

TEST(NormalsPeerPCL, FivePeople) { expect_agreement(io::read_pcd(data + "/pcl/five_people.pcd"), "five_people"); }

TEST(NormalsPeerPCL, TumDesk) {
  expect_agreement(depth_frame(data + "/tum/TUM_depth.png", 1.0 / 5000.0, 319.5, 239.5), "tum");
}

TEST(NormalsPeerPCL, ClopemaWrinkledPolo) {
  expect_agreement(depth_frame(data + "/clopema/cloD01158.png", 0.001, 320.0, 240.0), "clopema");
}

TEST(NormalsPeerPCL, SyntheticWrinkledCloth) {
  expect_agreement(harness::wrinkled_cloth(640, 480, 31), "wrinkled cloth");
}

}  // namespace
}  // namespace weft
