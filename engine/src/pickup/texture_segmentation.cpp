// Gabor magnitudes + Felzenszwalb–Huttenlocher segmentation (see the header).
#include "weft/engine/pickup/texture_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/segmentation.hpp>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

cv::Mat normalized(ConstImageView<float> intensity) {
  cv::Mat mat(intensity.height, intensity.width, CV_32F);
  for (int y = 0; y < mat.rows; ++y) {
    for (int x = 0; x < mat.cols; ++x) {
      const float v = intensity.at(x, y);
      mat.at<float>(y, x) = std::isnan(v) ? 0.0f : v;
    }
  }
  double lo = 0, hi = 0;
  cv::minMaxLoc(mat, &lo, &hi);
  mat.convertTo(mat, CV_32F, hi > lo ? 255.0 / (hi - lo) : 0.0, hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
  return mat;
}

struct GaborFilter {
  double wavelength_px;
  double theta;
};

// The bank in channel order: wavelengths as given, orientations within each.
std::vector<GaborFilter> gabor_bank(const TextureSegmentationParams& p) {
  std::vector<GaborFilter> bank;
  for (double wavelength : p.wavelengths_px) {
    for (int o = 0; o < p.orientations; ++o) bank.push_back({wavelength, std::numbers::pi * o / p.orientations});
  }
  return bank;
}

// The magnitude of the complex Gabor response, sqrt(even² + odd²).
cv::Mat gabor_magnitude(const cv::Mat& image, const GaborFilter& f) {
  const double sigma = 0.56 * f.wavelength_px;  // a one-octave bandwidth
  const int half = static_cast<int>(std::ceil(2.5 * sigma));
  const cv::Size size(2 * half + 1, 2 * half + 1);
  cv::Mat even, odd;
  cv::filter2D(image, even, CV_32F, cv::getGaborKernel(size, sigma, f.theta, f.wavelength_px, 0.5, 0, CV_32F));
  cv::filter2D(image, odd, CV_32F,
               cv::getGaborKernel(size, sigma, f.theta, f.wavelength_px, 0.5, std::numbers::pi / 2, CV_32F));
  cv::Mat magnitude;
  cv::magnitude(even, odd, magnitude);
  return magnitude;
}

// One channel per (wavelength, orientation). The filters are independent and were most of the
// segmentation's time, so they run on `threads` threads; each channel is the same whichever thread made it.
// They are handed out last first: the default wavelengths ascend, so the largest kernels start first and
// the threads finish together.
cv::Mat gabor_features(const cv::Mat& image, const TextureSegmentationParams& p, int threads) {
  const std::vector<GaborFilter> bank = gabor_bank(p);
  std::vector<cv::Mat> channels(bank.size());
  const int count = static_cast<int>(bank.size());
#pragma omp parallel for num_threads(std::max(1, std::min(threads, count))) schedule(dynamic, 1) if (threads > 1)
  for (int i = count - 1; i >= 0; --i) channels[i] = gabor_magnitude(image, bank[i]);
  cv::Mat features;
  cv::merge(channels, features);
  return features;
}

}  // namespace

Segmentation segment_texture(ConstImageView<float> intensity, const TextureSegmentationParams& params,
                             const ExecutionContext& ctx) {
  require(!intensity.empty() && intensity.planes == 1, ErrorCode::invalid_argument,
          "texture segmentation of an empty or multi-plane " + describe_size(intensity) + " image");
  require(!params.wavelengths_px.empty() && params.orientations > 0 && params.working_scale > 0 &&
              params.working_scale <= 1 && params.graph_k > 0 && params.min_region_px > 0,
          ErrorCode::invalid_argument, "texture segmentation parameters out of range");
  for (double w : params.wavelengths_px) {
    require(w >= 2 && w <= 64, ErrorCode::invalid_argument, "Gabor wavelength must lie in [2, 64] px");
  }
  cv::Mat image = normalized(intensity);
  cv::Mat small;
  cv::resize(image, small, cv::Size(), params.working_scale, params.working_scale, cv::INTER_AREA);
  if (small.empty()) small = image;
  const cv::Mat features = gabor_features(small, params, resolved_threads(ctx));
  const cv::Ptr<cv::ximgproc::segmentation::GraphSegmentation> graph =
      cv::ximgproc::segmentation::createGraphSegmentation(params.graph_sigma, params.graph_k, params.min_region_px);
  cv::Mat small_labels;
  graph->processImage(features, small_labels);
  cv::Mat labels;
  cv::resize(small_labels, labels, image.size(), 0, 0, cv::INTER_NEAREST);

  Segmentation s;
  s.labels = Image<std::int32_t>(intensity.width, intensity.height);
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  s.count = static_cast<int>(max_label) + 1;
  for (int y = 0; y < labels.rows; ++y) std::copy_n(labels.ptr<std::int32_t>(y), labels.cols, s.labels.view().row(y));
  return s;
}

}  // namespace weft::engine
