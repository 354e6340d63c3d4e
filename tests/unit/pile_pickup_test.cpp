// The pick-up stages of seed 002 §III in the engine: table plane, graspability, region order,
// reachability, the grasp check with retries, and the whole selection on a synthetic pile.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "weft/core/camera.hpp"
#include "weft/core/error.hpp"
#include "weft/engine/perception/table_plane.hpp"
#include "weft/engine/pickup/grasp_attempts.hpp"
#include "weft/engine/pickup/graspability.hpp"
#include "weft/engine/pickup/pile_pickup.hpp"
#include "weft/engine/pickup/region_order.hpp"
#include "weft/engine/robot/workspace_box.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/harness/check/ridge_cases.hpp"

namespace weft::engine {
namespace {

// A depth frame of a table `table_m` ahead of the camera with `height` (metres) standing on it, measured
// along the optical axis (good enough near the image centre), in millimetres.
DepthFrame frame_of(const Image<float>& height, double table_m) {
  DepthFrame f;
  f.depth = Image<std::uint16_t>(height.width(), height.height());
  f.camera.width = height.width();
  f.camera.height = height.height();
  f.camera.cx = height.width() / 2.0;
  f.camera.cy = height.height() / 2.0;
  for (int y = 0; y < height.height(); ++y) {
    for (int x = 0; x < height.width(); ++x) {
      f.depth.at(x, y) = static_cast<std::uint16_t>(std::lround(1000.0 * (table_m - height.at(x, y))));
    }
  }
  return f;
}

TEST(TablePlane, FindsTheTableUnderAPileWithOutliers) {
  Image<float> h(160, 120, 1, 0.0f);
  harness::add_fold(h.view(), {80, 60, 20, 10, 0.08});
  DepthFrame f = frame_of(h, 1.0);
  harness::CaseRandom random(3);
  for (int i = 0; i < 500; ++i) {
    f.depth.at(static_cast<int>(random.integer(0, 159)), static_cast<int>(random.integer(0, 119))) =
        static_cast<std::uint16_t>(random.integer(300, 3000));
  }
  const TablePlane a = fit_table_plane(to_cloud(f));
  const TablePlane b = fit_table_plane(to_cloud(f));
  EXPECT_EQ(a.d, b.d);                                       // same seed, same bits
  EXPECT_LT(a.nz, -std::cos(0.5 * std::numbers::pi / 180));  // the normal points back at the camera…
  EXPECT_NEAR(a.d, 1.0, 0.002);                              // …1 m away
  const Image<float> heights = height_map(to_cloud(f), a);
  EXPECT_NEAR(heights.at(80, 60), 0.08, 0.003);
  EXPECT_NEAR(heights.at(5, 5), 0.0, 0.003);
  EXPECT_THROW(fit_table_plane(OrganizedCloud(10, 10)), Error);  // no valid point
}

ridge::RidgePoint point(int x, int y) { return {x, y, 1.0f, 3.0f, 1.0f, 0.0f}; }

TEST(Graspability, PrefersHighNarrowFoldsAndRejectsTwoFolds) {
  GraspabilityParams p;
  p.metres_per_pixel = 0.002f;  // the 5 cm opening spans 25 px
  Image<float> narrow(100, 60, 1, 0.0f), broad(100, 60, 1, 0.0f), pair(100, 60, 1, 0.0f);
  harness::add_fold(narrow.view(), {50, 30, 90, 2.5, 0.04});  // a fold along y, crest at x = 50
  harness::add_fold(broad.view(), {50, 30, 90, 12, 0.015});
  harness::add_fold(pair.view(), {45, 30, 90, 2, 0.03});
  harness::add_fold(pair.view(), {55, 30, 90, 2, 0.03});
  const GripperPlacement high = place_gripper(narrow.view(), point(50, 30), p);
  const GripperPlacement low = place_gripper(broad.view(), point(50, 30), p);
  EXPECT_TRUE(high.single_fold);
  EXPECT_GT(high.candidate.volume_m3, 2 * low.candidate.volume_m3)
      << high.candidate.contact_height_m << " " << low.candidate.contact_height_m;
  EXPECT_LT(high.candidate.contact_height_m, 0.005f);
  EXPECT_FALSE(place_gripper(pair.view(), point(50, 30), p).single_fold);
  const std::vector<GraspCandidate> ranked = rank_by_graspability(narrow.view(), {point(10, 30), point(50, 30)}, p);
  ASSERT_EQ(ranked.size(), 1u);  // the flat spot at x = 10 holds no cloth worth grasping
  EXPECT_EQ(ranked[0].point.x, 50);
}

TEST(RegionOrder, HighestRegionFirstAndNoCandidatesNearBorders) {
  Image<std::int32_t> labels(40, 20);
  for (int y = 0; y < 20; ++y) {
    for (int x = 20; x < 40; ++x) labels.at(x, y) = 1;
  }
  const auto c = [](int x, int y, float height, float volume) {
    return GraspCandidate{point(x, y), height, 0, volume};
  };
  // Graspability order in, as rank_by_graspability gives it.
  const std::vector<GraspCandidate> candidates{c(5, 10, 0.05f, 9), c(30, 10, 0.09f, 8), c(19, 10, 0.2f, 7),
                                               c(33, 5, 0.02f, 6), c(8, 12, 0.01f, 5)};
  const std::vector<RankedGrasp> ranked = order_by_region(candidates, labels.view(), 3);
  ASSERT_EQ(ranked.size(), 4u);    // (19, 10) is on the border
  EXPECT_EQ(ranked[0].region, 1);  // region 1 holds the highest kept candidate (0.09)
  EXPECT_EQ(ranked[0].candidate.point.x, 30);
  EXPECT_EQ(ranked[1].candidate.point.x, 33);
  EXPECT_EQ(ranked[2].candidate.point.x, 5);
  EXPECT_EQ(ranked[3].candidate.point.x, 8);
}

TEST(WorkspaceBox, AnswersNoOutsideTheBox) {
  const WorkspaceBox box;
  EXPECT_TRUE(reachable(box, 0.0f, 0.0f, 1.0f));
  EXPECT_FALSE(reachable(box, 0.6f, 0.0f, 1.0f));
  EXPECT_FALSE(reachable(box, 0.0f, 0.0f, 2.0f));
  EXPECT_FALSE(reachable(box, 0.0f, std::nanf(""), 1.0f));
}

// A simulated robot whose first `failures` lifts leave the scene as it was (the fold slipped).
struct SimulatedLifts {
  Image<std::uint16_t> before;
  int failures;
  int lifts = 0;
  Image<std::uint16_t> operator()(const RankedGrasp&) {
    Image<std::uint16_t> after = before;
    if (lifts++ >= failures) {
      for (int y = 0; y < 20; ++y) {
        for (int x = 0; x < 20; ++x) after.at(x, y) = static_cast<std::uint16_t>(after.at(x, y) - 100);
      }
    }
    return after;
  }
};

TEST(GraspCheck, AFailedLiftIsDetectedAndRetried) {
  const Image<std::uint16_t> before(20, 20, 1, 1000);
  const std::vector<RankedGrasp> ranked(6, RankedGrasp{});
  SimulatedLifts two_failures{before, 2};
  const PickupOutcome retried = pick_with_retries(before.view(), ranked, std::ref(two_failures));
  EXPECT_TRUE(retried.picked);
  EXPECT_EQ(retried.attempts, 3);
  EXPECT_EQ(retried.picked_index, 2);
  EXPECT_EQ(retried.changes_m[0], 0.0);
  EXPECT_NEAR(retried.changes_m[2], 0.1, 1e-9);

  SimulatedLifts never{before, 100};
  const PickupOutcome failed = pick_with_retries(before.view(), ranked, std::ref(never));
  EXPECT_FALSE(failed.picked);
  EXPECT_EQ(failed.attempts, 4);  // the first try and 3 retries
  EXPECT_EQ(never.lifts, 4);
  EXPECT_THROW(pick_with_retries(before.view(), ranked, std::ref(never), {0.004, 0.001, -1}), Error);
}

TEST(PileGrasps, TopGraspIsOnTheHighestNarrowFold) {
  Image<float> h(320, 240, 1, 0.0f);
  harness::add_fold(h.view(), {120, 120, 70, 4, 0.05});   // high and narrow
  harness::add_fold(h.view(), {230, 110, 10, 14, 0.03});  // low and broad
  harness::add_noise(h.view(), 0.0005, 11);
  const PileGraspSelection s = select_pile_grasps(frame_of(h, 1.0), ConstImageView<float>{});
  ASSERT_FALSE(s.grasps.empty());
  const harness::Fold top{120, 120, 70, 4, 0.05};
  const ridge::RidgePoint& best = s.grasps.front().candidate.point;
  EXPECT_LE(std::fabs(harness::crest_distance(top, best.x, best.y)), 1.5) << best.x << "," << best.y;
  EXPECT_EQ(s.segments.labels.width(), 320);
}

}  // namespace
}  // namespace weft::engine
