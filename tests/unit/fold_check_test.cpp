// The fold check's pose search (fold_check.hpp) on masks drawn from known table polygons, seen by a camera
// 1.35 m above the table looking straight down.
#include "weft/engine/folding/fold_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "weft/core/error.hpp"

namespace weft::folding {
namespace {

TableCamera camera_above_table() {
  TableCamera camera;
  camera.pose.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // looking down, image y away from the robot
  camera.pose.translation() = Eigen::Vector3d(0, 0, 1.35);
  camera.plane = {0, 0, 1, -1.35f};  // the table z = 0 in the camera frame
  return camera;
}

// The pixels whose centre's table point lies inside `polygon` (even-odd rule).
Image<std::uint8_t> mask_of(const std::vector<Eigen::Vector2d>& polygon, const TableCamera& camera) {
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : polygon) pixels.push_back(table_pixel(camera, p));
  Image<std::uint8_t> mask(camera.intrinsics.width, camera.intrinsics.height);
  for (int y = 0; y < mask.height(); ++y) {
    for (int x = 0; x < mask.width(); ++x) {
      bool inside = false;
      for (std::size_t i = 0, j = pixels.size() - 1; i < pixels.size(); j = i++) {
        const Eigen::Vector2d &a = pixels[i], &b = pixels[j];
        if ((a.y() > y) != (b.y() > y) && x < a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) inside = !inside;
      }
      mask.at(x, y) = inside ? 255 : 0;
    }
  }
  return mask;
}

std::vector<Eigen::Vector2d> moved(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Isometry2d& motion) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : polygon) out.push_back(motion * p);
  return out;
}

const std::vector<Eigen::Vector2d> quarter_towel{{0, 0}, {0.2, 0}, {0.2, 0.27}, {0, 0.27}};

TEST(FoldCheck, FindsTheRegionAMatchPlacedCentimetresOff) {
  const TableCamera camera = camera_above_table();
  const Eigen::Isometry2d truth = Eigen::Translation2d(0.05, -0.1) * Eigen::Rotation2Dd(0.3);
  const Image<std::uint8_t> mask = mask_of(moved(quarter_towel, truth), camera);
  // The match slid the shape 3 cm along one edge and turned it 4° (what a rectangle's free vertices allow).
  const Eigen::Isometry2d start = truth * Eigen::Translation2d(0.03, 0.01) * Eigen::Rotation2Dd(0.07);
  EXPECT_LT(overlap(mask.view(), moved(quarter_towel, start), camera), 0.8);
  const FoldCheck check = check_fold(mask.view(), quarter_towel, start, camera);
  EXPECT_GT(check.overlap, 0.97);  // bound: a pixel (2.6 mm) of border on a 20 × 27 cm shape
  for (const auto& p : quarter_towel) EXPECT_LT((check.motion * p - truth * p).norm(), 0.006);  // two pixels
}

TEST(FoldCheck, DoesNotCallADifferentShapeTheFoldedOne) {
  const TableCamera camera = camera_above_table();
  // A fold that left a flap standing out: an L-shaped region where a rectangle was predicted.
  const std::vector<Eigen::Vector2d> l_shape{{0, 0}, {0.3, 0}, {0.3, 0.12}, {0.12, 0.12}, {0.12, 0.27}, {0, 0.27}};
  const Image<std::uint8_t> mask = mask_of(l_shape, camera);
  const FoldCheck check = check_fold(mask.view(), quarter_towel, Eigen::Isometry2d::Identity(), camera);
  EXPECT_LT(check.overlap, 0.8);  // the loop's min_overlap: no rigid pose makes an L a rectangle
}

TEST(FoldCheck, StaysWithinItsReachAndRejectsBadInput) {
  const TableCamera camera = camera_above_table();
  const Image<std::uint8_t> mask =
      mask_of(moved(quarter_towel, Eigen::Isometry2d(Eigen::Translation2d(0.2, 0))), camera);
  FoldCheckParams params;
  params.max_shift_m = 0.05;
  const FoldCheck check = check_fold(mask.view(), quarter_towel, Eigen::Isometry2d::Identity(), camera, params);
  const Eigen::Vector2d centre(0.1, 0.135);
  EXPECT_LE((check.motion * centre - centre).norm(), 0.05 + 1e-9);  // the region 20 cm away is not reached
  EXPECT_THROW(check_fold(mask.view(), {{0, 0}, {1, 0}}, Eigen::Isometry2d::Identity(), camera), Error);
  params.finest_shift_m = 0;
  EXPECT_THROW(check_fold(mask.view(), quarter_towel, Eigen::Isometry2d::Identity(), camera, params), Error);
}

}  // namespace
}  // namespace weft::folding
