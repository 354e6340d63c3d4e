// Table-colour mixture and GrabCut (garment_segmentation.hpp), on OpenCV's EM and grabCut.
#include "weft/engine/folding/garment_segmentation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>

#include "weft/core/error.hpp"

namespace weft::folding {
namespace {

Eigen::Vector3d pixel(ConstImageView<std::uint8_t> rgb, int x, int y) {
  return {static_cast<double>(rgb.at(x, y, 0)), static_cast<double>(rgb.at(x, y, 1)),
          static_cast<double>(rgb.at(x, y, 2))};
}

void require_rgb_and_mask(ConstImageView<std::uint8_t> rgb, ConstImageView<std::uint8_t> mask, const char* what) {
  require(rgb.planes == 3 && mask.planes >= 1, ErrorCode::invalid_argument,
          std::string(what) + ": needs an RGB image and a mask");
  require(rgb.width == mask.width && rgb.height == mask.height, ErrorCode::size_mismatch,
          std::string(what) + ": the image and the mask differ in size");
}

double percentile(std::vector<double> values, double q) {
  const std::size_t i = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(i), values.end());
  return values[i];
}

}  // namespace

double ColourMixture::log_likelihood(const Eigen::Vector3d& rgb) const {
  // log Σ exp(·) from the largest term, so that far-off colours do not underflow to the same value.
  double terms[16], largest = -INFINITY;
  const std::size_t n = std::min<std::size_t>(weights.size(), 16);
  for (std::size_t c = 0; c < n; ++c) {
    const Eigen::Vector3d d = rgb - means[c];
    terms[c] = log_normalizers[c] - 0.5 * d.dot(inverses[c] * d);
    largest = std::max(largest, terms[c]);
  }
  double sum = 0;
  for (std::size_t c = 0; c < n; ++c) sum += std::exp(terms[c] - largest);
  return largest + std::log(sum);
}

ColourMixture train_colour_mixture(ConstImageView<std::uint8_t> rgb, ConstImageView<std::uint8_t> background,
                                   const ColourMixtureParams& params) {
  require_rgb_and_mask(rgb, background, "colour mixture");
  require(params.components >= 1 && params.components <= 16 && params.max_samples >= 10 * params.components,
          ErrorCode::invalid_argument, "colour mixture: needs a component and 10 samples per component");
  std::vector<Eigen::Vector3d> all;
  for (int y = 0; y < rgb.height; ++y) {
    for (int x = 0; x < rgb.width; ++x) {
      if (background.at(x, y) != 0) all.push_back(pixel(rgb, x, y));
    }
  }
  require(all.size() >= static_cast<std::size_t>(10 * params.components), ErrorCode::invalid_argument,
          "colour mixture: too few background pixels to train on");
  const std::size_t stride = std::max<std::size_t>(1, all.size() / static_cast<std::size_t>(params.max_samples));
  cv::Mat samples(0, 3, CV_64F);
  for (std::size_t i = 0; i < all.size(); i += stride) {
    // Identical colours (a flat render) would make EM's covariances singular: each sample is spread
    // deterministically over its 8-bit quantization cell.
    const double q = static_cast<double>((i / stride) % 4) / 4.0 - 0.375;
    cv::Mat row = (cv::Mat_<double>(1, 3) << all[i].x() + q, all[i].y() - q, all[i].z() + 0.5 * q);
    samples.push_back(row);
  }
  cv::theRNG().state = params.seed;
  cv::Ptr<cv::ml::EM> em = cv::ml::EM::create();
  em->setClustersNumber(params.components);
  em->setCovarianceMatrixType(cv::ml::EM::COV_MAT_GENERIC);
  em->setTermCriteria(cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-6));
  require(em->trainEM(samples), ErrorCode::invalid_argument, "colour mixture: EM did not converge");
  ColourMixture mixture;
  const cv::Mat weights = em->getWeights(), means = em->getMeans();
  std::vector<cv::Mat> covariances;
  em->getCovs(covariances);
  for (int c = 0; c < params.components; ++c) {
    mixture.weights.push_back(weights.at<double>(0, c));
    mixture.means.emplace_back(means.at<double>(c, 0), means.at<double>(c, 1), means.at<double>(c, 2));
    Eigen::Matrix3d cov;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) cov(a, b) = covariances[static_cast<std::size_t>(c)].at<double>(a, b);
    }
    cov += Eigen::Matrix3d::Identity() * 0.25;  // at least the quantization's variance
    mixture.covariances.push_back(cov);
    mixture.inverses.push_back(cov.inverse());
    mixture.log_normalizers.push_back(std::log(mixture.weights.back()) -
                                      0.5 * std::log(std::pow(2 * std::numbers::pi, 3) * cov.determinant()));
  }
  std::vector<double> likelihoods;
  for (std::size_t i = 0; i < all.size(); i += stride) likelihoods.push_back(mixture.log_likelihood(all[i]));
  mixture.typical_log_likelihood = percentile(likelihoods, 0.10);
  mixture.unlikely_log_likelihood = percentile(likelihoods, 0.001) - params.margin;
  return mixture;
}

Image<std::uint8_t> segment_garment(ConstImageView<std::uint8_t> rgb, ConstImageView<std::uint8_t> region,
                                    const ColourMixture& background, const SegmentationParams& params) {
  require_rgb_and_mask(rgb, region, "garment segmentation");
  const int w = rgb.width, h = rgb.height;
  cv::Mat image(h, w, CV_8UC3), trimap(h, w, CV_8U);
  bool any_garment = false, any_background = false;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.at<cv::Vec3b>(y, x) = {rgb.at(x, y, 2), rgb.at(x, y, 1), rgb.at(x, y, 0)};  // OpenCV's BGR
      std::uint8_t label = cv::GC_BGD;
      if (region.at(x, y) != 0) {
        const double l = background.log_likelihood(pixel(rgb, x, y));
        label = l >= background.typical_log_likelihood   ? cv::GC_BGD
                : l < background.unlikely_log_likelihood ? cv::GC_FGD
                                                         : cv::GC_PR_FGD;
      }
      trimap.at<std::uint8_t>(y, x) = label;
      any_garment |= label == cv::GC_FGD;
      any_background |= label == cv::GC_BGD;
    }
  }
  Image<std::uint8_t> mask(w, h, 1);
  for (int y = 0; y < h; ++y) std::fill_n(&mask.at(0, y), w, std::uint8_t{0});
  if (!any_garment) return mask;
  if (any_background) {
    // GrabCut only where the trimap is not sure background, and a margin round it for its background model:
    // the garment is a small part of the frame.
    std::vector<cv::Point> open;
    cv::findNonZero(trimap != cv::GC_BGD, open);
    const cv::Rect box = (cv::boundingRect(open) + cv::Size(2 * params.margin_px, 2 * params.margin_px) -
                          cv::Point(params.margin_px, params.margin_px)) &
                         cv::Rect(0, 0, w, h);
    cv::Mat part = trimap(box).clone(), bgd, fgd;
    cv::theRNG().state = 1;  // GrabCut's k-means initialization of its colour models
    cv::grabCut(image(box).clone(), part, cv::Rect(), bgd, fgd, params.grabcut_iterations, cv::GC_INIT_WITH_MASK);
    part.copyTo(trimap(box));
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t t = trimap.at<std::uint8_t>(y, x);
      mask.at(x, y) = t == cv::GC_FGD || t == cv::GC_PR_FGD ? 255 : 0;
    }
  }
  return mask;
}

}  // namespace weft::folding
