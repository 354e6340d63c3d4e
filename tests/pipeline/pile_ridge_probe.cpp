// Render, select, probe: one frame of a scene through the pick-up pipeline, against the scene's meshes.
#include "pile_ridge_probe.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "weft/engine/pickup/pile_pickup.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/ray_caster.hpp"

namespace weft::testing_crests {

PileProbe probe_pile(const hw_emul::Scene& scene, bool sensor_model, std::uint64_t seed) {
  hw_emul::SensorModel model;
  model.enabled = sensor_model;
  const hw_emul::RenderedFrame frame = hw_emul::DepthRenderer(scene).render(seed, model);
  const engine::PileGraspParams params;
  const engine::PileGraspSelection s = engine::select_pile_grasps({frame.depth_mm, 0.001, scene.camera}, {}, params);
  ridge::CrestRefineParams unjudged = engine::crest_params(params, static_cast<float>(s.table.d / scene.camera.fx));
  unjudged.straight_within_px = 0;
  const std::vector<ridge::RidgePoint> pruned = ridge::prune(s.ridge_maps.view(), s.ridges.view(), params.prune);
  const hw_emul::RayCaster meshes(scene);
  return {probe_points(meshes, {scene.camera, scene.camera_to_world}, s.points),
          static_cast<int>(ridge::refine_to_crest(s.height.view(), pruned, unjudged).size())};
}

void expect_on_the_mesh_crests(const PileProbe& probe, const std::string& what, int min_points) {
  const ProbeCounts& c = probe.counts;
  std::printf(
      "%s: %d pruned points (%d before the straightness check), %d on a mesh crest; within 1 px %d (of the "
      "top's own stretch %d), within 3 px %d, within 10 deg %d\n",
      what.c_str(), c.points, probe.unjudged, c.on_crest, c.within_1px, c.within_1px_of_top, c.within_3px,
      c.within_10deg);
  ASSERT_GE(c.points, min_points) << what;
  EXPECT_GE(c.points, 0.4 * probe.unjudged) << what;
  EXPECT_GE(c.on_crest, 0.88 * c.points) << what;
  EXPECT_GE(c.within_3px, 0.95 * c.on_crest) << what;
  EXPECT_GE(c.within_1px, 0.83 * c.on_crest) << what;
  EXPECT_GE(c.within_1px_of_top, 0.9 * c.on_crest) << what;
  EXPECT_GE(c.within_10deg, 0.9 * c.on_crest) << what;
}

}  // namespace weft::testing_crests
