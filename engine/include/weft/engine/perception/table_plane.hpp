// The table under the pile (seed 002 §III-A): the dominant plane of the organized cloud by RANSAC, and the
// height map the ridge filter reads, each point's distance above that plane.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"
#include "weft/core/point_cloud.hpp"

namespace weft::engine {

// n·p + d = 0 with |n| = 1 and n pointing towards the camera (d > 0 for a plane in front of it).
struct TablePlane {
  float nx = 0, ny = 0, nz = -1;
  float d = 0;
  int inliers = 0;  // points within the threshold of the refined plane

  float distance(float x, float y, float z) const { return nx * x + ny * y + nz * z + d; }
};

struct TablePlaneParams {
  float inlier_distance_m = 0.01f;  // a point within this of a hypothesis supports it
  int iterations = 100;             // hypotheses drawn (three valid points each)
  int sample_stride = 4;            // hypotheses are scored on every stride-th row and column
  std::uint64_t seed = 1;           // same seed → same plane, to the bit
};

// RANSAC: the hypothesis with most inliers on the subsampled grid, refined by least squares (the smallest
// eigenvector of the inliers' covariance) over every inlier of the full cloud. Throws weft::Error
// (invalid_argument) with fewer than 3 valid points or bad parameters.
TablePlane fit_table_plane(const OrganizedCloud& cloud, const TablePlaneParams& params = {});

// Each point's signed distance above the plane (metres, towards the camera); NaN where the cloud has none.
Image<float> height_map(const OrganizedCloud& cloud, const TablePlane& plane);

}  // namespace weft::engine
