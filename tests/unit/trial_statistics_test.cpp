// The arithmetic of `weft trials`: the Wilson interval, reason kinds and the episode schedule.
#include <gtest/gtest.h>

#include "weft/core/error.hpp"
#include "weft/harness/trials/trial_run.hpp"

namespace weft::harness {
namespace {

TEST(Wilson95, MatchesTheClosedForm) {
  // Values of the score interval at z = 1.96, worked out independently (Python, the formula of Wilson 1927).
  const auto table3 = wilson95(76, 96);  // seed 002's whole pipeline
  EXPECT_NEAR(table3[0], 0.69999753, 1e-7);
  EXPECT_NEAR(table3[1], 0.86089171, 1e-7);
  const auto none = wilson95(0, 10);
  EXPECT_DOUBLE_EQ(none[0], 0.0);
  EXPECT_NEAR(none[1], 0.27753280, 1e-7);
  const auto all = wilson95(10, 10);
  EXPECT_NEAR(all[0], 0.72246720, 1e-7);
  EXPECT_LE(all[1], 1.0);
  EXPECT_EQ(wilson95(0, 0), (std::array<double, 2>{0.0, 1.0}));  // no trials: nothing is known
}

TEST(ReasonKind, CountsReasonsThatDifferOnlyInTheirNumbersTogether) {
  EXPECT_EQ(reason_kind("largest deformation 17.3 cm exceeds d_thresh 5.0 cm after 3 strokes"),
            "largest deformation # cm exceeds d_thresh # cm after # strokes");
  EXPECT_EQ(reason_kind("1 of 2 folds confirmed"), reason_kind("0 of 3 folds confirmed"));
  EXPECT_EQ(reason_kind("no garment"), "no garment");
}

TEST(TrialSchedule, IsRoundRobinAndFixedByTheSeed) {
  TrialOptions o;
  o.trials = 7;
  o.seed = 1;
  const auto a = schedule_episodes(o);
  ASSERT_EQ(a.size(), 7u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].type, o.types[i % 3]) << i;
  const auto again = schedule_episodes(o);
  o.seed = 7;
  const auto other = schedule_episodes(o);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].seed, again[i].seed);
    EXPECT_NE(a[i].seed, other[i].seed);
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(a[i].seed, a[j].seed);  // every episode its own garments
  }
}

TEST(TrialSchedule, RejectsBadOptionsNamingThem) {
  const auto message = [](TrialOptions o) {
    try {
      schedule_episodes(o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  TrialOptions o;
  o.task = "fold-a-sock";
  EXPECT_NE(message(o).find("unknown task 'fold-a-sock'"), std::string::npos);
  o = {};
  o.trials = 0;
  EXPECT_NE(message(o).find("--trials"), std::string::npos);
  o = {};
  o.types = {hw_emul::GarmentType::cap};
  EXPECT_NE(message(o).find("cap"), std::string::npos);
  o = {};
  o.fault_rate = 2;
  EXPECT_NE(message(o).find("--faults"), std::string::npos);
}

}  // namespace
}  // namespace weft::harness
