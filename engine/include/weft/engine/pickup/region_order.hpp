// Combining segments and grasp candidates (seed 002 §III-C): reject regions without candidates and
// candidates near region borders; order regions by their highest candidate, candidates within a region by
// graspability.
#pragma once

#include <cstdint>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/engine/pickup/graspability.hpp"

namespace weft::engine {

struct RankedGrasp {
  GraspCandidate candidate;
  int region = 0;
};

// `candidates` most graspable first (as rank_by_graspability returns them). A candidate is dropped when any
// pixel within border_px (Chebyshev distance) belongs to another region. Regions are ordered by the highest
// candidate they contain (the one closest to the camera; ties: lower label), and within each region the
// candidates keep their graspability order. Throws weft::Error for a negative border.
std::vector<RankedGrasp> order_by_region(const std::vector<GraspCandidate>& candidates,
                                         ConstImageView<std::int32_t> labels, int border_px);

}  // namespace weft::engine
