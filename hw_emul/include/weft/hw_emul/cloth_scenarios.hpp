// The cloth scenarios of issue 5, built on ClothSimulation: garments dropped and crumpled on the table, a
// pile, and garments hanging from grasped points.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "weft/hw_emul/cloth_simulation.hpp"
#include "weft/hw_emul/garment.hpp"

namespace weft::hw_emul {

// Garments dropped one above the other from a crumpled start (compressed in-plane with seeded bumps, so the
// stretch constraints buckle them) and simulated until they settle on the table (z = 0).
// Returns each garment with its mesh in its settled, world-frame shape.
std::vector<Garment> drop_and_crumple(const std::vector<Garment>& garments, std::uint64_t seed,
                                      const ClothParameters& parameters = {});

// A flat garment laid on the table front up (its frame's z, out of the front, is the world's up), the
// middle of its footprint at `centre` (x, y) and its lowest vertex 2 mm above the table top.
Garment laid_flat(const Garment& garment, const Eigen::Vector2f& centre);

// A garment held at the named landmarks by grippers at the given world positions, hanging under gravity
// until it settles. The garment's mesh comes back in its hanging, world-frame shape. A `crumple_m` > 0
// bends the flat start out of its plane by seeded smooth bumps of that amplitude, so the garment settles
// with folds and twists (as one lifted from a pile does) rather than as a flat sheet.
Garment hang(const Garment& garment, const std::vector<std::string>& grasped_landmarks,
             const std::vector<Eigen::Vector3f>& gripper_positions, const ClothParameters& parameters = {},
             float crumple_m = 0, std::uint64_t crumple_seed = 0);

}  // namespace weft::hw_emul
