// The pick-up pipeline's pruned ridge points on a rendered scene, probed against the scene's own meshes
// (mesh_crests.hpp): shared by the pile-3 checks of ridge_rendered_test.cpp and ridge_pile_seeds_test.cpp.
#pragma once

#include <cstdint>

#include "mesh_crests.hpp"
#include "weft/hw_emul/scene.hpp"

namespace weft::testing_crests {

// Renders `scene` with its camera (the Kinect sensor model with `seed`, or the exact depth), runs
// engine::select_pile_grasps (what `weft pickup` runs) on the frame and probes every pruned ridge point.
ProbeCounts probe_pile(const hw_emul::Scene& scene, bool sensor_model, std::uint64_t seed);

}  // namespace weft::testing_crests
