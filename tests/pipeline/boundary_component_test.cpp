// The boundary component of a cap's opening (seed 004 §IV) on frames rendered by hw_emul's `cap-hanging`
// scene, fixed seeds: the chosen cycle must trace the true rim. The truth is the rim of the cap's mesh (its
// only open boundary: the edges used by one triangle) projected into the image. Metrics: the mean distance
// of the chosen contour's pixels to the projected rim, and the IoU of the regions the two enclose; for the
// boundary grasp, the 3D distance of the grasped point to the mesh rim.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "weft/engine/boundary/boundary_component.hpp"
#include "weft/engine/boundary/boundary_grasp.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/named_scenes.hpp"

namespace weft {
namespace {

constexpr int frames_per_detection = 3;

struct CapFrames {
  hw_emul::Scene scene;
  Image<float> frames;  // metres, NaN = no reading
};

CapFrames render_cap(std::uint64_t seed) {
  CapFrames c{hw_emul::make_named_scene("cap-hanging", seed), {}};
  const hw_emul::DepthRenderer renderer(c.scene);
  c.frames = Image<float>(c.scene.camera.width, c.scene.camera.height, frames_per_detection);
  for (int i = 0; i < frames_per_detection; ++i) {
    const hw_emul::RenderedFrame f = renderer.render(seed * 100 + static_cast<std::uint64_t>(i));
    for (int y = 0; y < f.depth_mm.height(); ++y)
      for (int x = 0; x < f.depth_mm.width(); ++x) {
        const std::uint16_t mm = f.depth_mm.at(x, y);
        c.frames.at(x, y, i) = mm == 0 ? NAN : 0.001f * mm;
      }
  }
  return c;
}

Eigen::Vector3d to_camera(const hw_emul::Scene& s, const Eigen::Vector3f& world) {
  return (s.camera_to_world.inverse() * world).cast<double>();
}

cv::Point2d project(const CameraIntrinsics& c, const Eigen::Vector3d& p) {
  return {c.cx + c.fx * p.x() / p.z(), c.cy + c.fy * p.y() / p.z()};
}

const hw_emul::SceneObject& cap_object(const hw_emul::Scene& s) {
  return *std::find_if(s.objects.begin(), s.objects.end(),
                       [](const hw_emul::SceneObject& o) { return o.garment_id == 1; });
}

// The cap's rim: the mesh edges that only one triangle uses (its only open boundary), as vertex pairs.
std::vector<std::pair<int, int>> rim_edges(const hw_emul::SceneObject& cap) {
  std::map<std::pair<int, int>, int> uses;
  for (const Eigen::Vector3i& t : cap.mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  std::vector<std::pair<int, int>> rim;
  for (const auto& [edge, n] : uses)
    if (n == 1) rim.push_back(edge);
  return rim;
}

// The rim in the image: its vertices projected and put in order of their angle around the rim's centre (the
// rim is a circle, its image convex).
std::vector<cv::Point2d> projected_rim(const hw_emul::Scene& s) {
  const hw_emul::SceneObject& cap = cap_object(s);
  std::vector<int> rim;
  for (const auto& [a, b] : rim_edges(cap)) rim.push_back(a), rim.push_back(b);
  std::sort(rim.begin(), rim.end());
  rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int v : rim) centre += to_camera(s, cap.mesh.vertices[static_cast<std::size_t>(v)]);
  centre /= static_cast<double>(rim.size());
  const cv::Point2d c = project(s.camera, centre);
  std::vector<cv::Point2d> points;
  for (int v : rim) points.push_back(project(s.camera, to_camera(s, cap.mesh.vertices[static_cast<std::size_t>(v)])));
  std::sort(points.begin(), points.end(), [&](const cv::Point2d& a, const cv::Point2d& b) {
    return std::atan2(a.y - c.y, a.x - c.x) < std::atan2(b.y - c.y, b.x - c.x);
  });
  return points;
}

// The distance in 3D (world frame) from p to the nearest point of the cap's mesh rim.
double distance_to_rim(const hw_emul::Scene& s, const Eigen::Vector3d& p) {
  const hw_emul::SceneObject& cap = cap_object(s);
  double best = INFINITY;
  for (const auto& [i, j] : rim_edges(cap)) {
    const Eigen::Vector3d a = cap.mesh.vertices[static_cast<std::size_t>(i)].cast<double>();
    const Eigen::Vector3d ab = cap.mesh.vertices[static_cast<std::size_t>(j)].cast<double>() - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

Eigen::Vector3d gripper_in_camera(const hw_emul::Scene& s) {
  const hw_emul::SceneObject& gripper = *std::find_if(s.objects.begin(), s.objects.end(),
                                                      [](const hw_emul::SceneObject& o) { return o.garment_id == 0; });
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& v : gripper.mesh.vertices) mean += v;
  return to_camera(s, mean / static_cast<float>(gripper.mesh.vertices.size()));
}

double distance_to_polyline(const cv::Point2d& p, const std::vector<cv::Point2d>& closed) {
  double best = INFINITY;
  for (std::size_t i = 0; i < closed.size(); ++i) {
    const cv::Point2d a = closed[i], b = closed[(i + 1) % closed.size()], ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.dot(ab)), 0.0, 1.0);
    best = std::min(best, cv::norm(p - (a + t * ab)));
  }
  return best;
}

double iou(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b, cv::Size size) {
  const auto fill = [&](const std::vector<cv::Point2d>& polygon) {
    cv::Mat mask = cv::Mat::zeros(size, CV_8U);
    std::vector<cv::Point> p;
    for (const cv::Point2d& q : polygon) p.emplace_back(cvRound(q.x), cvRound(q.y));
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{p}, cv::Scalar(255));
    return mask;
  };
  const cv::Mat ma = fill(a), mb = fill(b);
  return static_cast<double>(cv::countNonZero(ma & mb)) / std::max(1, cv::countNonZero(ma | mb));
}

class CapOpening : public testing::TestWithParam<std::uint64_t> {};

TEST_P(CapOpening, ChosenCycleTracesTheProjectedRim) {
  const CapFrames cap = render_cap(GetParam());
  const boundary::Roi roi = boundary::roi_around(gripper_in_camera(cap.scene), 0.3, cap.scene.camera);
  const boundary::Detection d = boundary::detect(cap.frames.view(), cap.scene.camera, roi, {});
  ASSERT_TRUE(d.chosen.has_value()) << d.failure;
  const std::vector<cv::Point2d> rim = projected_rim(cap.scene);
  std::vector<cv::Point2d> contour;
  double distance = 0;
  for (const contour::Pixel& p : d.contour) {
    contour.emplace_back(p.x, p.y);
    distance += distance_to_polyline(contour.back(), rim);
  }
  distance /= static_cast<double>(contour.size());
  const double overlap = iou(contour, rim, cv::Size(cap.scene.camera.width, cap.scene.camera.height));
  RecordProperty("mean_distance_px", std::to_string(distance));
  RecordProperty("iou", std::to_string(overlap));
  std::printf("seed %lu: %zu cycles, chosen %zu px, convex %.2f, mean distance %.2f px, IoU %.3f, %zu corners\n",
              static_cast<unsigned long>(GetParam()), d.search.cycles.size(), d.contour.size(), d.chosen_convex_ratio,
              distance, overlap, d.corners.size());
  // The skeleton runs down the middle of the edge band, which straddles the rim's depth jump: about 3 px off
  // the mesh rim on a 120×30 px ellipse (measured 2.9–3.5 px, IoU 0.72–0.80 for seeds 1–3).
  EXPECT_LT(distance, 4.0);
  EXPECT_GT(overlap, 0.65);
  // And the selection picked the rim, not merely something near it: no other simple cycle of the frame
  // matches it clearly better (seed 2 has a second route round the same rim, 0.02 better).
  double best = 0;
  for (std::size_t i = 0; i < d.search.cycles.size(); ++i) {
    std::vector<cv::Point2d> other;
    for (const contour::Pixel& p : boundary::cycle_contour(d, i)) other.emplace_back(p.x, p.y);
    best = std::max(best, iou(other, rim, cv::Size(cap.scene.camera.width, cap.scene.camera.height)));
  }
  EXPECT_GT(overlap, best - 0.05);
  EXPECT_GE(d.corners.size(), 3u);
  EXPECT_EQ(d.polygon_3d.size(), d.corners.size());                             // every corner has a reading near it
  for (const Eigen::Vector3d& p : d.polygon_3d) EXPECT_NEAR(p.z(), 0.78, 0.1);  // the rim is ~0.78 m away
}

// The boundary grasp (eqs. 1–5) on the detected 3D polygon, in the world frame (z up). Metric: the grasped
// point, halfway between the chosen segment's end points, lies within 2 cm (3D) of the mesh rim; the
// approach is at most 20° from the table plane; the pose vectors are unit and orthogonal; the hand's
// position is 7 cm along the approach.
TEST_P(CapOpening, BoundaryGraspHoldsTheRim) {
  const CapFrames cap = render_cap(GetParam());
  const boundary::Roi roi = boundary::roi_around(gripper_in_camera(cap.scene), 0.3, cap.scene.camera);
  const boundary::Detection d = boundary::detect(cap.frames.view(), cap.scene.camera, roi, {});
  ASSERT_TRUE(d.chosen.has_value()) << d.failure;
  const boundary::GraspParams params;
  const std::optional<boundary::BoundaryGrasp> g =
      boundary::boundary_grasp_seen(d.polygon_3d, cap.scene.camera_to_world.cast<double>(), std::nullopt, params);
  ASSERT_TRUE(g.has_value());
  const Eigen::Vector3d held = 0.5 * (g->segment.points.front() + g->segment.points.back());
  const double off_rim = distance_to_rim(cap.scene, held);
  const double elevation_deg = std::asin(std::abs(g->approach.z())) * 180 / std::numbers::pi;
  std::printf("seed %lu: grasped point %.1f mm from the rim, approach %.1f° from the table, %zu polygon points\n",
              static_cast<unsigned long>(GetParam()), 1000 * off_rim, elevation_deg, d.polygon_3d.size());
  RecordProperty("grasp_off_rim_mm", std::to_string(1000 * off_rim));
  EXPECT_LT(off_rim, 0.02);
  EXPECT_LE(elevation_deg, params.max_elevation_deg + 1e-6);
  EXPECT_NEAR(g->approach.norm(), 1, 1e-9);
  EXPECT_NEAR(g->orientation.norm(), 1, 1e-9);
  EXPECT_NEAR(g->approach.dot(g->orientation), 0, 1e-9);
  EXPECT_TRUE(g->position.isApprox(held + params.reach_m * g->approach, 1e-9));
  // The thumb goes into the opening: the approach points away from the camera, as the line of sight does.
  EXPECT_GT(g->approach.dot(held - cap.scene.camera_to_world.translation().cast<double>()), 0);
}

INSTANTIATE_TEST_SUITE_P(Seeds, CapOpening, testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace weft
