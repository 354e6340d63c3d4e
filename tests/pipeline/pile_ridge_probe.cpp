// Render, select, probe: one frame of a scene through the pick-up pipeline, against the scene's meshes.
#include "pile_ridge_probe.hpp"

#include "weft/engine/pile_pickup.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/ray_caster.hpp"

namespace weft::testing_crests {

ProbeCounts probe_pile(const hw_emul::Scene& scene, bool sensor_model, std::uint64_t seed) {
  hw_emul::SensorModel model;
  model.enabled = sensor_model;
  const hw_emul::RenderedFrame frame = hw_emul::DepthRenderer(scene).render(seed, model);
  const engine::PileGraspSelection s = engine::select_pile_grasps({frame.depth_mm, 0.001, scene.camera}, {});
  const hw_emul::RayCaster meshes(scene);
  return probe_points(meshes, {scene.camera, scene.camera_to_world}, s.points);
}

}  // namespace weft::testing_crests
