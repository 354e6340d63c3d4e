// k-means clusters of dense FINDDD descriptors (descriptor_clusters.hpp).
#include "weft/engine/recognition/descriptor_clusters.hpp"

#include <limits>
#include <opencv2/core.hpp>
#include <string>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

void copy_descriptor(const finddd::DescriptorImage& d, int x, int y, float* row) {
  for (int p = 0; p < d.descriptors.planes(); ++p) row[p] = d.descriptors.at(x, y, p);
}

cv::Mat sample_descriptors(const finddd::DescriptorImage& d, int step) {
  cv::Mat samples(0, d.descriptors.planes(), CV_32F);
  cv::Mat row(1, d.descriptors.planes(), CV_32F);
  for (int y = 0; y < d.valid.height(); y += step) {
    for (int x = 0; x < d.valid.width(); x += step) {
      if (d.valid.at(x, y) == 0) continue;
      copy_descriptor(d, x, y, row.ptr<float>());
      samples.push_back(row);
    }
  }
  return samples;
}

int nearest_centre(const cv::Mat& centres, const float* descriptor) {
  int best = 0;
  float best_distance = std::numeric_limits<float>::infinity();
  for (int c = 0; c < centres.rows; ++c) {
    const float* centre = centres.ptr<float>(c);
    float distance = 0;
    for (int p = 0; p < centres.cols; ++p) distance += (descriptor[p] - centre[p]) * (descriptor[p] - centre[p]);
    if (distance < best_distance) best_distance = distance, best = c;
  }
  return best;
}

}  // namespace

DescriptorClusters cluster_descriptors(const finddd::DescriptorImage& d, const ClusterParams& params) {
  require(params.clusters >= 2 && params.clusters <= max_clusters, ErrorCode::invalid_argument,
          "k = " + std::to_string(params.clusters) + " clusters (expected 2 … " + std::to_string(max_clusters) + ")");
  require(params.sample_step >= 1 && params.attempts >= 1 && params.max_iterations >= 1, ErrorCode::invalid_argument,
          "sample_step, attempts and max_iterations must be positive");
  const cv::Mat samples = sample_descriptors(d, params.sample_step);
  require(
      samples.rows >= params.clusters, ErrorCode::invalid_argument,
      std::to_string(samples.rows) + " sampled valid descriptors, fewer than k = " + std::to_string(params.clusters));

  // cv::kmeans draws its k-means++ seeds from the calling thread's cv::theRNG(); seeding it makes runs repeat.
  cv::theRNG().state = params.seed;
  cv::Mat sample_labels, centres;
  DescriptorClusters out;
  out.compactness =
      cv::kmeans(samples, params.clusters, sample_labels,
                 cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, params.max_iterations, 1e-6),
                 params.attempts, cv::KMEANS_PP_CENTERS, centres);

  out.labels = Image<std::int32_t>(d.valid.width(), d.valid.height());
  out.sizes.assign(static_cast<std::size_t>(params.clusters), 0);
  std::vector<float> descriptor(static_cast<std::size_t>(d.descriptors.planes()));
  for (int y = 0; y < d.valid.height(); ++y) {
    for (int x = 0; x < d.valid.width(); ++x) {
      if (d.valid.at(x, y) == 0) {
        out.labels.at(x, y) = -1;
        continue;
      }
      copy_descriptor(d, x, y, descriptor.data());
      const int label = nearest_centre(centres, descriptor.data());
      out.labels.at(x, y) = label;
      ++out.sizes[static_cast<std::size_t>(label)];
    }
  }
  return out;
}

}  // namespace weft::engine
