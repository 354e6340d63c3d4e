// An episode's verdict names the first stage that failed, whichever it is, and succeeds only when the
// engine's checks and hw_emul's truth both say folded (truth judging the garment's true type); an unfolding
// or spreading that fell short fails only a garment that did not end folded (seed 002 §VII-B).
#include <gtest/gtest.h>

#include "weft/harness/trials/episode_verdict.hpp"

namespace weft::harness {
namespace {

using hw_emul::GarmentType;

// A loop whose stages all passed, for a garment the forest called `garment_class`.
engine::RobotLoopResult all_passed(const std::string& garment_class = "towel/corner") {
  engine::RobotLoopResult r;
  r.garment_class = garment_class;
  for (const char* s : {"pick_up", "unfolding", "spreading", "folding"}) r.verdicts.push_back({s, true, {}});
  return r;
}

hw_emul::FoldTruth folded_truth(GarmentType type = GarmentType::towel) {
  hw_emul::FoldTruth t;
  t.garment_on_area = true;
  t.type = type;
  t.folded = true;
  t.laid_at_desired_points = true;
  return t;
}

TEST(EpisodeVerdict, FoldedOnlyWhenEngineAndTruthAgree) {
  const EpisodeVerdict v = judge_episode(all_passed(), folded_truth(), GarmentType::towel);
  EXPECT_TRUE(v.success());
  EXPECT_EQ(v.summary(), "folded");
  ASSERT_EQ(v.stages.size(), 5u);
  EXPECT_EQ(v.stages[1].stage, "recognition");  // judged by truth, right after pick-up
}

TEST(EpisodeVerdict, NamesEachEngineStageThatFails) {
  for (std::size_t failing = 0; failing < 4; ++failing) {
    engine::RobotLoopResult r = all_passed();
    const std::string stage = r.verdicts[failing].stage;
    r.verdicts[failing] = {stage, false, "injected failure"};
    const EpisodeVerdict v = judge_episode(r, folded_truth(), GarmentType::towel);
    EXPECT_EQ(v.failed_stage, stage);
    if (stage == "pick_up" || stage == "folding") {
      EXPECT_FALSE(v.success());
      EXPECT_EQ(v.summary(), "failed at " + stage + ": injected failure");
    } else {  // a stage on the way: the garment still ended folded
      EXPECT_TRUE(v.success());
      EXPECT_EQ(v.summary(), "folded (" + stage + " fell short: injected failure)");
    }
  }
}

TEST(EpisodeVerdict, AStageThatFellShortFailsAGarmentThatWasNotFolded) {
  engine::RobotLoopResult r = all_passed();
  r.verdicts[2] = {"spreading", false, "largest deformation 7.0 cm exceeds d_thresh 4.0 cm after 3 strokes"};
  r.verdicts[3] = {"folding", false, "1 of 2 folds confirmed by perception"};
  const EpisodeVerdict v = judge_episode(r, folded_truth(), GarmentType::towel);
  EXPECT_FALSE(v.success());
  EXPECT_EQ(v.summary(), "failed at spreading: " + r.verdicts[2].reason);
}

TEST(EpisodeVerdict, AFoldingTheEngineDidNotConfirmIsATruthOnlyDisagreement) {
  engine::RobotLoopResult r = all_passed();
  r.verdicts.back() = {"folding", false, "1 of 2 folds confirmed by perception"};
  const EpisodeVerdict v = judge_episode(r, folded_truth(), GarmentType::towel);
  EXPECT_FALSE(v.success());
  EXPECT_TRUE(v.truth_folded);
  EXPECT_FALSE(v.engine_folded);
}

TEST(EpisodeVerdict, TruthFailsAFoldTheEngineConfirmed) {
  hw_emul::FoldTruth truth = folded_truth();
  truth.folded = false;
  truth.reason = "its corners do not stack";
  const EpisodeVerdict v = judge_episode(all_passed(), truth, GarmentType::towel);
  EXPECT_FALSE(v.success());
  EXPECT_TRUE(v.engine_folded);
  EXPECT_EQ(v.summary(), "failed at folding: hw_emul truth: its corners do not stack");
}

TEST(EpisodeVerdict, TruthFailsAnUnfoldingLaidBetweenTheWrongPoints) {
  hw_emul::FoldTruth truth = folded_truth();
  truth.laid_at_desired_points = false;
  truth.laid_reason = "truth: laid between corner_a (2.0 cm away) and corner_c (3.0 cm), not a pair of desired points";
  EXPECT_EQ(judge_episode(all_passed(), truth, GarmentType::towel).summary(),
            "folded (unfolding fell short: " + truth.laid_reason + ")");
  truth.folded = false;
  truth.reason = "its corners do not stack";
  const EpisodeVerdict v = judge_episode(all_passed(), truth, GarmentType::towel);
  EXPECT_FALSE(v.success());
  EXPECT_EQ(v.summary(), "failed at unfolding: " + truth.laid_reason);
}

TEST(EpisodeVerdict, TruthFailsAPickUpThatLiftedTwoGarments) {
  hw_emul::FoldTruth truth = folded_truth();
  truth.garments_lifted = 2;
  const EpisodeVerdict v = judge_episode(all_passed(), truth, GarmentType::towel);
  EXPECT_FALSE(v.success());
  EXPECT_FALSE(v.truth_folded);
  EXPECT_EQ(v.summary(), "failed at pick_up: hw_emul truth: 2 garments came up together, not one");
  truth.garments_lifted = 1;
  EXPECT_TRUE(judge_episode(all_passed(), truth, GarmentType::towel).success());
}

TEST(EpisodeVerdict, ATowelFoldedAsATShirtFailsAtRecognition) {
  const EpisodeVerdict v = judge_episode(all_passed("tshirt/hem"), folded_truth(), GarmentType::towel);
  EXPECT_FALSE(v.success());
  EXPECT_FALSE(v.truth_folded);
  EXPECT_EQ(v.summary(), "failed at recognition: the forest says tshirt/hem, it is a towel");
}

TEST(EpisodeVerdict, WithoutAPickNothingElseIsJudged) {
  engine::RobotLoopResult r;
  r.verdicts.push_back({"pick_up", false, "no candidate came up within 4 attempts"});
  const EpisodeVerdict v = judge_episode(r, hw_emul::FoldTruth{}, GarmentType::shorts);
  ASSERT_EQ(v.stages.size(), 1u);
  EXPECT_EQ(v.summary(), "failed at pick_up: no candidate came up within 4 attempts");
}

}  // namespace
}  // namespace weft::harness
