// The contour types several tasks share: a pixel of a traced contour (boundary detection, folding's Moore
// contour) and a closed contour in the table plane (spreading's C_g and C_t, the loop's laid garment).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace weft::contour {

struct Pixel {
  int x = 0;
  int y = 0;
  friend bool operator==(const Pixel&, const Pixel&) = default;
};

}  // namespace weft::contour

namespace weft::engine {

using Contour2 = std::vector<Eigen::Vector2d>;  // a closed contour: the last point joins the first

}  // namespace weft::engine
