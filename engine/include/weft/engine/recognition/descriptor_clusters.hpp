// Pixel-wise clusters of dense FINDDD descriptors: a look at what the descriptor separates (ridges, saddles,
// flat cloth), as seed 000's Figure 7 shows it (§6.1.2; the paper used spectral clustering, weft uses k-means,
// cv::kmeans with k-means++ seeding).
#pragma once

#include <cstdint>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/kernels/finddd.hpp"

namespace weft::engine {

struct ClusterParams {
  int clusters = 10;       // k: 2 … max_clusters (the paper's Figure 7 shows 5, 10, 20 and 25)
  std::uint64_t seed = 1;  // the same seed gives the same labels
  int sample_step = 4;     // the centres are fitted on the valid pixels of every sample_step-th row and column
  int attempts = 3;        // cv::kmeans restarts; the most compact wins
  int max_iterations = 50;
};

inline constexpr int max_clusters = 64;

struct DescriptorClusters {
  Image<std::int32_t> labels;       // per pixel: 0 … k − 1, or −1 where the descriptor is invalid
  std::vector<std::int64_t> sizes;  // pixels per cluster
  double compactness = 0;           // cv::kmeans' sum of squared distances over the fitted sample
};

// Fits k centres on a sample of the valid descriptors, then gives every valid pixel its nearest centre
// (squared L2; a tie goes to the lower index). weft::Error: k out of range, sample_step < 1, attempts < 1,
// fewer sampled descriptors than k.
DescriptorClusters cluster_descriptors(const finddd::DescriptorImage& descriptors, const ClusterParams& params);

}  // namespace weft::engine
