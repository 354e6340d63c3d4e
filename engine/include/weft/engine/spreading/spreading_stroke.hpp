// The spreading action of seed 002 §V, eqs. (8)–(10): from the largest deformation, where the brush starts
// and ends and where the other arm holds the garment down, all on one line in the table plane.
#pragma once

#include <Eigen/Core>

#include "weft/engine/spreading/deformation_windows.hpp"

namespace weft::engine {

struct SpreadingStroke {
  Eigen::Vector2d hold{0, 0};   // p_h, eq. (10)
  Eigen::Vector2d start{0, 0};  // p_i, eq. (9)
  Eigen::Vector2d end{0, 0};    // p_f, eq. (8)
};

// p_f = v_m + p_c; p_i = p_c + |v_m| (p_g − p_c)/|p_g − p_c|: the brush starts inside the garment, towards
// its centroid p_g, so a folded part is swept from within; p_h = p_i + d_h (p_i − p_f)/|p_i − p_f|, behind
// the start by `hold_distance_m` (d_h) so the arms do not collide. Throws weft::Error for a deformation not
// found, a centroid on p_c, a zero v_m, or d_h ≤ 0.
SpreadingStroke spreading_stroke(const Deformation& deformation, const Eigen::Vector2d& garment_centroid,
                                 double hold_distance_m);

}  // namespace weft::engine
