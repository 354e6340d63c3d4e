// Flat garment outlines: the polygon a garment makes laid out flat, which edges are openings, where its
// landmarks are, and which part of the garment a point belongs to.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "weft/hw_emul/garment.hpp"

namespace weft::hw_emul {

struct GarmentOutline {
  std::vector<Eigen::Vector2f> corners;  // counter-clockwise, metres; y = 0 at the hem or leg ends
  std::vector<bool> edge_is_opening;     // edge i runs from corner i to corner i + 1 (cyclic)
  std::map<std::string, Eigen::Vector2f> landmarks;
  float body_half_width = 0;  // |x| beyond this is a sleeve (tops)
  float crotch_y = 0;         // below this is a leg (bottoms)
  float collar_y = 0;         // above this, near the centre, is the collar (0: no collar)
  bool single_layer = false;  // a towel is one sheet of cloth
};

// The outline of a flat garment type (every type but the cap), stretched by the given factors.
GarmentOutline flat_outline(GarmentType type, float width_scale, float length_scale);

GarmentPart part_at(const GarmentOutline& outline, GarmentType type, const Eigen::Vector2f& point);

}  // namespace weft::hw_emul
