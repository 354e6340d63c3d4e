// The spread-out templates of seed 002 §V for the robot loop: each garment type's contour laid out flat,
// from hw_emul's procedural garment of that type (Algorithm 2's "template image I_t of spread-out garment").
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "weft/engine/spreading/table_contour.hpp"

namespace weft::harness {

// Per distinct type in `class_names` (the part before '/'): the outer contour of make_garment(type, seed)
// seen from its front, rasterized at `cell_m` and traced as the loop traces the laid garment, `points`
// points, counter-clockwise, metres in the garment frame. Throws weft::Error for an unknown type.
std::map<std::string, engine::Contour2> spread_templates(const std::vector<std::string>& class_names,
                                                         std::uint64_t seed, int points = 240, double cell_m = 0.005);

}  // namespace weft::harness
