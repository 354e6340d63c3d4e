// Writing a rendered scene to disk: the files `weft scene` produces.
#pragma once

#include <cstdint>
#include <string>

#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/scene.hpp"

namespace weft::hw_emul {

// Writes depth.png (uint16 mm), rgb.png, labels.png (garment id), cloud.pcd (organized, from the sensor
// depth), mesh.ply (every object, world frame), truth.json (camera, camera_to_world as 4 rows, garments,
// landmarks in the camera frame with their pixels) and preview.png (depth | RGB | labels) into `directory`,
// which must exist.
void write_scene_files(const Scene& scene, const RenderedFrame& frame, std::uint64_t seed,
                       const std::string& directory);

}  // namespace weft::hw_emul
