// Eqs. (8)–(10) of seed 002 (spreading_stroke.hpp).
#include "weft/engine/spreading/spreading_stroke.hpp"

#include "weft/core/error.hpp"

namespace weft::engine {

SpreadingStroke spreading_stroke(const Deformation& deformation, const Eigen::Vector2d& garment_centroid,
                                 double hold_distance_m) {
  require(deformation.found, ErrorCode::invalid_argument, "spreading stroke: no deformation was found");
  require(hold_distance_m > 0, ErrorCode::invalid_argument, "spreading stroke: d_h must be > 0");
  const Eigen::Vector2d& p_c = deformation.centroid;
  const Eigen::Vector2d& v_m = deformation.mean_vector;
  const Eigen::Vector2d inward = garment_centroid - p_c;
  require(inward.norm() > 1e-9 && v_m.norm() > 1e-9, ErrorCode::invalid_argument,
          "spreading stroke: the deformation's centre is the garment's centroid, or its mean vector is zero");
  SpreadingStroke s;
  s.end = v_m + p_c;                                 // (8)
  s.start = p_c + v_m.norm() * inward.normalized();  // (9)
  const Eigen::Vector2d back = s.start - s.end;
  require(back.norm() > 1e-9, ErrorCode::invalid_argument, "spreading stroke: the stroke has no length");
  s.hold = s.start + hold_distance_m * back.normalized();  // (10)
  return s;
}

}  // namespace weft::engine
