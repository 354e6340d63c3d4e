// Seeded depth sequences for the normal-based edge cross-check and benchmarks: k noisy frames of tilted,
// wavy and stepped surfaces with holes of every kind (NaN, 0, negative, inf) and extreme depths.
#pragma once

#include <string>

#include "weft/core/camera.hpp"
#include "weft/core/image.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/normal_edges.hpp"

namespace weft::harness {

struct NormalEdgeCase {
  Image<float> frames;  // one plane per frame
  CameraIntrinsics camera;
  normal_edges::Params params;
  std::string description;
};

NormalEdgeCase random_normal_edge_case(CaseRandom& random, int index);

}  // namespace weft::harness
