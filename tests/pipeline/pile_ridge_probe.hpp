// The pick-up pipeline's pruned ridge points on a rendered scene, probed against the scene's own meshes
// (mesh_crests.hpp): shared by the pile-3 checks of ridge_rendered_test.cpp and ridge_pile_seeds_test.cpp.
#pragma once

#include <cstdint>
#include <string>

#include "mesh_crests.hpp"
#include "weft/hw_emul/scene.hpp"

namespace weft::testing_crests {

// The probed points, and how many points the refinement would keep without its straightness check
// (CrestRefineParams::straight_within_px), so that what that check drops is reported beside the accuracy.
struct PileProbe {
  ProbeCounts counts;
  int unjudged = 0;
};

// Renders `scene` with its camera (the Kinect sensor model with `seed`, or the exact depth), runs
// engine::select_pile_grasps (what `weft pickup` runs) on the frame and probes every pruned ridge point.
PileProbe probe_pile(const hw_emul::Scene& scene, bool sensor_model, std::uint64_t seed);

// Prints the probe's figures and checks them against the floors of the pile-3 checks (just under what was
// measured on pile-3 seeds 1–3 × {exact depth, Kinect seeds 1–2}: ridge_pile_seeds_test.cpp): at least
// min_points points, 88 % of them on a mesh crest; of those 95 % within 3 px, 83 % within 1 px of the cap's
// middle, 90 % within 1 px of the top's own stretch, 90 % within 10°; and the straightness check keeps
// 40 % of the refined points.
void expect_on_the_mesh_crests(const PileProbe& probe, const std::string& what, int min_points);

}  // namespace weft::testing_crests
