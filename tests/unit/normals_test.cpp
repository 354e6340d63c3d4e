// Surface normals: exact geometry (a plane, a sphere), the NaN rules of weft/kernels/normals.hpp and the
// errors for bad input, in every backend usable here.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "../usable_backend_test.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/normal_cases.hpp"
#include "weft/kernels/normals.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

constexpr float nan_f = std::numeric_limits<float>::quiet_NaN();

class Normals : public UsableBackendTest<HotPath::normals> {
 protected:
  void SetUp() override {
    UsableBackendTest::SetUp();
    ctx.backend = GetParam();
  }
  ExecutionContext ctx;
};

CameraIntrinsics small_camera(int w, int h) {
  CameraIntrinsics camera;
  camera.cx = (w - 1) / 2.0;
  camera.cy = (h - 1) / 2.0;
  camera.width = w;
  camera.height = h;
  return camera;
}

// atan2 of |n × e| and n·e: acos near 1 would turn the float output's 1e-7 length error into 0.01°.
double angle_deg(const Image<float>& n, int u, int v, double ex, double ey, double ez) {
  const double nx = n.at(u, v, 0), ny = n.at(u, v, 1), nz = n.at(u, v, 2);
  const double cx = ny * ez - nz * ey, cy = nz * ex - nx * ez, cz = nx * ey - ny * ex;
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), nx * ex + ny * ey + nz * ez) * 180.0 / std::numbers::pi;
}

// The plane n·p = d with n = (0.2, −0.3, −1): every normal is n normalized, towards the camera, curvature ≈ 0.
TEST_P(Normals, PlaneGivesItsExactNormal) {
  const int w = 61, h = 47;
  const auto cloud = harness::cloud_from_depth(w, h, small_camera(w, h), [&](int u, int v) {
    const double rx = (u - (w - 1) / 2.0) / 525.0, ry = (v - (h - 1) / 2.0) / 525.0;
    return -1.5 / (0.2 * rx - 0.3 * ry - 1.0);  // ray p = z·(rx, ry, 1) meets 0.2x − 0.3y − z = −1.5
  });
  for (const normals::Method m : {normals::Method::covariance, normals::Method::average_3d_gradient}) {
    normals::NormalParams params;
    params.method = m;
    const Image<float> n = normals::compute(cloud, params, ctx);
    int valid = 0;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        if (!normals::has_normal(n.view(), u, v)) continue;
        ++valid;
        EXPECT_LT(angle_deg(n, u, v, 0.2, -0.3, -1.0), 1e-3) << u << "," << v;
        if (m == normals::Method::covariance)
          EXPECT_LT(n.at(u, v, 3), 1e-5f);
        else
          EXPECT_TRUE(std::isnan(n.at(u, v, 3)));
      }
    }
    // Side 10 windows start 5 px left/up and end 4 px right/down of their pixel (PCL's placement).
    const int margin = m == normals::Method::covariance ? 0 : 1;
    EXPECT_EQ(valid, (w - 9 - 2 * margin) * (h - 9 - 2 * margin));
  }
}

// A sphere of radius 0.5 m centred 1.5 m ahead: normals are radial, towards the camera.
TEST_P(Normals, SphereGivesRadialNormals) {
  const int w = 81, h = 81;
  const double r = 0.5, c = 1.5;
  const auto cloud = harness::cloud_from_depth(w, h, small_camera(w, h), [&](int u, int v) {
    const double rx = (u - 40.0) / 525.0, ry = (v - 40.0) / 525.0;
    const double a = rx * rx + ry * ry + 1.0;  // |t·ray − (0,0,c)|² = r², nearest root
    const double disc = c * c - a * (c * c - r * r);
    return disc < 0 ? std::numeric_limits<double>::quiet_NaN() : (c - std::sqrt(disc)) / a;
  });
  normals::NormalParams params;
  params.normal_smoothing_size = 5.0f;
  const Image<float> n = normals::compute(cloud, params, ctx);
  int valid = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (!normals::has_normal(n.view(), u, v)) continue;
      ++valid;
      const double px = cloud.x.at(u, v), py = cloud.y.at(u, v), pz = cloud.z.at(u, v);
      EXPECT_LT(angle_deg(n, u, v, px, py, pz - c), 0.5) << u << "," << v;
      EXPECT_GT(n.at(u, v, 3), 0.0f);  // a curved patch has a positive surface variation
    }
  }
  EXPECT_GT(valid, 3000);
}

// Missing points, holes, depth jumps and an all-NaN cloud.
TEST_P(Normals, NanRules) {
  const int w = 40, h = 30;
  auto cloud = harness::cloud_from_depth(w, h, small_camera(w, h), [&](int u, int) { return u < 20 ? 1.0 : 1.5; });
  cloud.x.at(10, 15) = cloud.y.at(10, 15) = cloud.z.at(10, 15) = nan_f;
  const Image<float> n = normals::compute(cloud, {}, ctx);
  EXPECT_FALSE(normals::has_normal(n.view(), 10, 15));  // missing point
  EXPECT_FALSE(normals::has_normal(n.view(), 12, 15));  // chamfer distance 2 from an edge: smoothing ≤ 2
  EXPECT_FALSE(normals::has_normal(n.view(), 19, 5));   // next to the 0.5 m depth jump
  EXPECT_FALSE(normals::has_normal(n.view(), 21, 5));
  EXPECT_TRUE(normals::has_normal(n.view(), 15, 5));  // distance 4 from the jump: a 4×4 window
  EXPECT_FALSE(normals::has_normal(n.view(), 1, 1));  // no window fits at the border
  for (int p = 0; p < normals::normal_planes; ++p) EXPECT_TRUE(std::isnan(n.at(10, 15, p)));

  const OrganizedCloud empty_frame(w, h);  // every point missing: all NaN, not an error
  const Image<float> none = normals::compute(empty_frame, {}, ctx);
  for (int i = 0; i < w * h * normals::normal_planes; ++i) ASSERT_TRUE(std::isnan(none.data()[i]));
}

void expect_error(const std::function<void()>& f, ErrorCode code, const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "no weft::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST_P(Normals, BadInputIsAClearError) {
  expect_error([&] { normals::compute(OrganizedCloud(), {}, ctx); }, ErrorCode::invalid_argument, "empty");
  OrganizedCloud cloud = harness::wrinkled_cloth(32, 24, 3);
  OrganizedCloud mismatched = cloud;
  mismatched.x = Image<float>(31, 24);
  expect_error([&] { normals::compute(mismatched, {}, ctx); }, ErrorCode::size_mismatch, "differ in size");
  Image<float> wrong(32, 24, 3);
  expect_error([&] { normals::compute(cloud, {}, wrong.view(), ctx); }, ErrorCode::size_mismatch, "normal image");
  OrganizedCloud infinite = cloud;
  infinite.z.at(5, 6) = std::numeric_limits<float>::infinity();
  expect_error([&] { normals::compute(infinite, {}, ctx); }, ErrorCode::invalid_argument, "u=5, v=6");
  OrganizedCloud partial = cloud;
  partial.x.at(7, 8) = nan_f;
  expect_error([&] { normals::compute(partial, {}, ctx); }, ErrorCode::invalid_argument, "u=7, v=8");
  normals::NormalParams small;
  small.normal_smoothing_size = 2.0f;
  expect_error([&] { normals::compute(cloud, small, ctx); }, ErrorCode::invalid_argument, "normal_smoothing_size");
  normals::NormalParams flat;
  flat.max_depth_change_factor = 0.0f;
  expect_error([&] { normals::compute(cloud, flat, ctx); }, ErrorCode::invalid_argument, "max_depth_change_factor");
}

INSTANTIATE_TEST_SUITE_P(AllBackends, Normals, testing::Values(Backend::reference, Backend::simd, Backend::opencl),
                         backend_name);

}  // namespace
}  // namespace weft
