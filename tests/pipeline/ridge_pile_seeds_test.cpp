// pile-3 with seeds 1 and 3 (label slow: each seed drops and crumples three garments), rendered smooth: the
// pruned ridge points (refined onto the crest, as `weft pickup` ranks them) against the meshes' own crests,
// as ridge_rendered_test.cpp checks seed 2. Measured with dihedral bending, friction between the layers and
// the default level-1 ridge pyramid (exact depth and Kinect seeds 1–2): seed 1, 33–48 points (68–77 before
// the refinement's straightness check), 90–97 % on a mesh crest, of those 90–93 % within 1 px of the cap's
// middle, all within 3 px, 93–98 % within 10°; seed 3, 44–52 points (101–102 before it), 90–93 % on a mesh
// crest, of those 94–100 % within 1 px, all within 3 px, 96–98 % within 10°. Checked: the floors of
// expect_on_the_mesh_crests (pile_ridge_probe.hpp), at least 12 points.
#include <gtest/gtest.h>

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
      const std::string what = "pile-3 seed " + std::to_string(seed) + ", noise seed " + std::to_string(noise_seed);
      // A shot with too few points fails fatally inside the check; the other shots would say nothing more.
      ASSERT_NO_FATAL_FAILURE(testing_crests::expect_on_the_mesh_crests(
          testing_crests::probe_pile(scene, noise_seed > 0, noise_seed), what, 12));
    }
  }
}

}  // namespace
}  // namespace weft
