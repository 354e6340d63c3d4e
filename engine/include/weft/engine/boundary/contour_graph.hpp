// The contour graph of a skeleton (seed 004, §IV-A.3): nodes where a skeleton pixel has at least three
// 8-neighbours, edges by tracing the 8-connected contour lines between them. A multigraph: two nodes may be
// joined by several edges, and an edge may return to its own node; each edge keeps its pixel path.
//
// Lines that end freely (a pixel with one neighbour) are not edges: a free end cannot lie on a simple cycle,
// which is all the graph is for. A closed contour without any node is not represented either — the paper
// accepts this, since the boundary of a garment's opening always meets other contours.
#pragma once

#include <cstdint>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/engine/perception/contour_types.hpp"

namespace weft::contour {

struct ContourEdge {
  int from = 0;             // node index
  int to = 0;               // node index (== from for a loop)
  std::vector<Pixel> path;  // the pixels strictly between the two node pixels, in order from `from`
};

struct ContourGraph {
  std::vector<Pixel> nodes;  // in raster order
  std::vector<ContourEdge> edges;
};

// `skeleton`: one plane, non-zero = skeleton pixel (as zhang_suen::thin writes it), pixels outside the
// image are background. Throws weft::Error(invalid_argument) for an empty or multi-plane image.
ContourGraph build_contour_graph(ConstImageView<std::uint8_t> skeleton);

}  // namespace weft::contour
