// pile-3 with seeds 1 and 3 (label slow: each seed drops and crumples three garments), rendered smooth: the
// pruned ridge points (refined onto the crest, as `weft pickup` ranks them) against the meshes' own crests,
// as ridge_rendered_test.cpp checks seed 2. Measured (exact depth and Kinect seeds 1–2): 25–92 points,
// 82–92 % of them on a mesh crest; of those 97–100 % within 3 px, 81–91 % within 1 px of the cap's middle
// (the strict figure), 91–100 % within 1 px of the top's own stretch (within 0.25 mm of the top), 70–96 %
// within 10°. Before the refinement cut each line along the fold at its own cliffs: 30–102 points, 75–89 %
// within 1 px, 78–85 % within 10° (seed 1, Kinect 1, now 16 of 23 within 10° against 21 of 27: the points
// it lost lay at layer edges, the misses are real direction errors on broad tops). Checked: 80 % on a
// crest, 95 %, 80 %, 90 %, 65 %.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "pile_ridge_probe.hpp"
#include "weft/hw_emul/named_scenes.hpp"

namespace weft {
namespace {

TEST(RidgeOnPile, PrunedPointsOfSmoothPile3SeedsOneAndThreeLieOnTheMeshCrests) {
  for (const std::uint64_t seed : {1, 3}) {
    hw_emul::Scene scene = hw_emul::make_named_scene("pile-3", seed);
    hw_emul::smooth_garments(scene);
    for (const std::uint64_t noise_seed : {0, 1, 2}) {  // 0: the exact depth
      const testing_crests::ProbeCounts c = testing_crests::probe_pile(scene, noise_seed > 0, noise_seed);
      const std::string what = "pile-3 seed " + std::to_string(seed) + ", noise seed " + std::to_string(noise_seed);
      std::printf("%s: %d pruned points, %d on a mesh crest; within 1 px %d (of the top's own stretch %d), "
                  "within 3 px %d, within 10 deg %d\n",
                  what.c_str(), c.points, c.on_crest, c.within_1px, c.within_1px_of_top, c.within_3px, c.within_10deg);
      ASSERT_GE(c.points, 20) << what;
      EXPECT_GE(c.on_crest, 0.8 * c.points) << what;
      EXPECT_GE(c.within_3px, 0.95 * c.on_crest) << what;
      EXPECT_GE(c.within_1px, 0.8 * c.on_crest) << what;
      EXPECT_GE(c.within_1px_of_top, 0.9 * c.on_crest) << what;
      EXPECT_GE(c.within_10deg, 0.65 * c.on_crest) << what;
    }
  }
}

}  // namespace
}  // namespace weft
