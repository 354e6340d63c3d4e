// The coat-check loop's pieces (seed 004 §V-B): the pick-up hand chosen from the orientation vector, the
// episode's verdict combining the engine's checks with truth, the shared tally, and bad parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "weft/core/error.hpp"
#include "weft/engine/boundary/polygon_distance.hpp"
#include "weft/engine/tasks/coat_check.hpp"
#include "weft/harness/trials/coat_check_episode.hpp"
#include "weft/harness/trials/coat_check_trials.hpp"
#include "weft/harness/trials/task_tally.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft {
namespace {

TEST(PickupHand, IsTheArmOnWhoseSideTheOrientationVectorPoints) {
  boundary::PickupGrasp g;
  g.orientation = Eigen::Vector3d(-0.6, 0.8, 0);
  EXPECT_EQ(engine::pickup_hand(g), 0);  // arm 0 is the left one
  g.orientation = Eigen::Vector3d(0.6, -0.8, 0);
  EXPECT_EQ(engine::pickup_hand(g), 1);
}

TEST(PolygonDistance, IsTheNearestEdgeTheClosingOneIncluded) {
  const std::vector<Eigen::Vector3d> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_DOUBLE_EQ(boundary::distance_to_polygon(square, {0.5, 0.5, 0}), 0.5);
  EXPECT_DOUBLE_EQ(boundary::distance_to_polygon(square, {0, 0.5, 0}), 0);  // on the edge back to the first corner
  EXPECT_DOUBLE_EQ(boundary::distance_to_polygon(square, {2, 0.5, 0}), 1);
  EXPECT_DOUBLE_EQ(boundary::distance_to_polygon(square, {0.5, 0.5, 2}), std::sqrt(4.25));
  EXPECT_TRUE(std::isinf(boundary::distance_to_polygon({}, {0, 0, 0})));
}

engine::CoatCheckResult all_passed() {
  engine::CoatCheckResult loop;
  loop.verdicts = {{"picked", true, {}}, {"boundary_perceived", true, {}}, {"boundary_regrasp", true, {}}};
  return loop;
}

harness::CoatCheckTruth all_true() {
  harness::CoatCheckTruth truth;
  truth.picked = truth.boundary.perceived = truth.rim.held = true;
  return truth;
}

TEST(CoatCheckVerdict, PassesAStageOnlyWhenTheEngineAndTruthAgree) {
  EXPECT_TRUE(all_passed().rim_held());
  const auto agreed = harness::judge_coat_check(all_passed(), all_true());
  ASSERT_EQ(agreed.size(), 3u);
  for (const auto& v : agreed) EXPECT_TRUE(v.passed) << v.stage;

  harness::CoatCheckTruth off_rim = all_true();
  off_rim.boundary.perceived = false;
  off_rim.boundary.reason = "the polygon lies 40 mm from the rim";
  const auto judged = harness::judge_coat_check(all_passed(), off_rim);
  ASSERT_EQ(judged.size(), 2u);  // the trial is aborted at the first failed subtask (§V-B.3)
  EXPECT_TRUE(judged[0].passed);
  EXPECT_FALSE(judged[1].passed);
  EXPECT_EQ(judged[1].reason, "truth: the polygon lies 40 mm from the rim");

  engine::CoatCheckResult missed = all_passed();
  missed.verdicts[2] = {"boundary_regrasp", false, "the rim is not seen between the jaws"};
  EXPECT_FALSE(missed.rim_held());
  const auto engine_failed = harness::judge_coat_check(missed, all_true());
  ASSERT_EQ(engine_failed.size(), 3u);
  EXPECT_EQ(engine_failed[2].reason, "the rim is not seen between the jaws");

  engine::CoatCheckResult not_picked;
  not_picked.verdicts = {{"picked", false, "no cap seen on the table"}};
  EXPECT_EQ(harness::judge_coat_check(not_picked, all_true()).size(), 1u);
}

TEST(TaskTally, CountsReachedStagesFailuresAndDisagreements) {
  harness::TaskTally t;
  harness::count_episode(t, {{"picked", true, {}}, {"boundary_perceived", false, "found in 1 of 4 looks"}}, false,
                         false, false);
  harness::count_episode(t, {{"picked", true, {}}, {"boundary_perceived", false, "found in 0 of 4 looks"}}, false, true,
                         false);
  harness::count_episode(t, {{"picked", false, "no cap"}}, false, false, true);
  EXPECT_EQ(t.total.trials, 3);
  EXPECT_EQ(t.total.successes, 0);
  EXPECT_EQ(t.stages["picked"].trials, 3);
  EXPECT_EQ(t.stages["picked"].successes, 2);
  EXPECT_EQ(t.stages["boundary_perceived"].trials, 2);
  EXPECT_EQ(t.failures["boundary_perceived"]["found in # of # looks"], 2);
  EXPECT_EQ(t.engine_only, 1);
  EXPECT_EQ(t.truth_only, 1);
}

TEST(DetectionQuality, CountsPolygonsOnAndOffTheRimOfHeldCapsOnly) {
  std::vector<harness::CoatCheckEpisodeResult> episodes(5);
  const double means[] = {0.004, 0.006, 0.05, 0.002, 0};
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    episodes[i].held_up = i != 4;  // the last was never picked
    episodes[i].boundary_found = i != 3;
    episodes[i].truth.boundary.mean_m = means[i];
    episodes[i].truth.boundary.perceived = means[i] > 0 && means[i] < 0.02;
    episodes[i].truth.boundary.rim_covered = 0.1 * static_cast<double>(i + 1);
  }
  const harness::DetectionQuality q = harness::detection_quality(episodes);
  EXPECT_EQ(q.held_caps, 4);
  EXPECT_EQ(q.found, 3);
  EXPECT_EQ(q.on_rim, 2);                    // the 5 cm polygon is a false positive
  EXPECT_DOUBLE_EQ(q.median_mean_m, 0.006);  // of 4, 6 and 50 mm
  EXPECT_DOUBLE_EQ(q.p90_mean_m, 0.05);
  EXPECT_DOUBLE_EQ(q.median_rim_covered, 0.2);  // of the two on the rim (0.1, 0.2), the upper middle
  EXPECT_EQ(harness::detection_quality({}).found, 0);
}

TEST(CoatCheckTrials, ScheduleIsSeededAndBadOptionsNameThemselves) {
  harness::TrialOptions o;
  o.task = "coat-check";
  o.trials = 3;
  o.seed = 9;
  const auto a = harness::schedule_coat_check(o), again = harness::schedule_coat_check(o);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].seed, again[0].seed);
  EXPECT_NE(a[0].seed, a[1].seed);
  o.seed = 10;
  EXPECT_NE(harness::schedule_coat_check(o)[0].seed, a[0].seed);
  o.trials = 0;
  EXPECT_THROW(harness::schedule_coat_check(o), Error);
  o.trials = 1;
  o.task = "fold-from-pile";
  EXPECT_THROW(harness::schedule_coat_check(o), Error);
}

TEST(CoatCheckLoop, RejectsBadParametersAndAOneArmedRobot) {
  hw_emul::WorkcellOptions options;
  options.rest_frames = 0;
  hw_emul::Workcell cell({hw_emul::make_garment(hw_emul::GarmentType::cap, 1)}, options);
  engine::CoatCheckParams p;
  p.min_detections = p.looks + 1;
  EXPECT_THROW(engine::run_coat_check(cell, p), Error);
  p = {};
  p.approach_elevations_deg.clear();
  EXPECT_THROW(engine::run_coat_check(cell, p), Error);
  options.dual_arm = false;
  hw_emul::Workcell one_arm({hw_emul::make_garment(hw_emul::GarmentType::cap, 1)}, options);
  EXPECT_THROW(engine::run_coat_check(one_arm, {}), Error);
}

}  // namespace
}  // namespace weft
