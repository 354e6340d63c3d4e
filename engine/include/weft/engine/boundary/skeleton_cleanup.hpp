// Zhang-Suen skeletons are 8-connected but not minimal: a diagonal staircase keeps the corner pixel of every
// step, which then has three neighbours and becomes a node of the contour graph (seed 004 §IV-A.3), with a
// tiny triangle of edges around it. Removing those corners first leaves nodes only at real junctions.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"

namespace weft::contour {

// Deletes, in raster order and in place, every set pixel P with two orthogonal 4-neighbours set (N and E, E
// and S, S and W or W and N) and the three pixels opposite them clear (for N and E: S, W and SW). Such a P is
// a simple point: its set neighbours stay connected through the two 4-neighbours, which touch each other,
// and the cleared pixels it joins were background already, so neither a component nor a hole is made or
// lost. Returns the number of pixels deleted. Outside the image is background.
int remove_staircase_corners(ImageView<std::uint8_t> skeleton);

}  // namespace weft::contour
