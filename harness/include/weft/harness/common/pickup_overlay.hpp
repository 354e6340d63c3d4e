// The picture `weft pickup --png` writes: the height map in grey, segment borders, ridge pixels, pruned
// ridge points and the ranked grasps with their virtual gripper.
#pragma once

#include <string>

#include "weft/engine/pickup/pile_pickup.hpp"

namespace weft::harness {

// Writes the overlay of `selection` as an RGB PNG at `path` (weft::Error(bad_file) when it cannot).
// `metres_per_pixel` sizes the drawn gripper as graspability saw it.
void write_pickup_overlay(const std::string& path, const engine::PileGraspSelection& selection,
                          const engine::JawGripper& gripper, float metres_per_pixel);

}  // namespace weft::harness
