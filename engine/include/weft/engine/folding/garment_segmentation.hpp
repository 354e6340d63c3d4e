// Where the garment lies on the table (seed 002 §VI-A, Fig. 9): a Gaussian mixture of the background's RGB
// colour learned from a frame without the garment, a trimap from each pixel's likelihood under it (likely:
// background, unlikely: garment, between: unknown) that initializes GrabCut, and GrabCut's mask.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "weft/core/image.hpp"

namespace weft::folding {

// A mixture of normal densities over RGB triples in [0, 255].
struct ColourMixture {
  std::vector<double> weights;
  std::vector<Eigen::Vector3d> means;
  std::vector<Eigen::Matrix3d> covariances;
  std::vector<Eigen::Matrix3d> inverses;  // of the covariances, and
  std::vector<double> log_normalizers;    // log(weight / sqrt((2π)³ det)), kept for speed
  double typical_log_likelihood = 0;      // the 10th percentile over the training pixels
  double unlikely_log_likelihood = 0;     // the 0.1th percentile over the training pixels, less a margin

  double log_likelihood(const Eigen::Vector3d& rgb) const;
};

struct ColourMixtureParams {
  int components = 3;       // the paper's three for a wooden table (at most 16)
  int max_samples = 20000;  // training pixels, drawn evenly from the mask
  double margin = 4.0;      // nats below the least likely training pixels for a sure garment pixel
  std::uint64_t seed = 1;   // EM's initial clustering: same seed → same mixture
};

// Maximum-likelihood mixture by EM (OpenCV's cv::ml::EM, k-means initialized where the paper uses the
// binary-tree palette design) over the pixels of `rgb` (3 planes) where `background` is non-zero. Throws
// weft::Error for mismatched sizes or fewer training pixels than 10 per component.
ColourMixture train_colour_mixture(ConstImageView<std::uint8_t> rgb, ConstImageView<std::uint8_t> background,
                                   const ColourMixtureParams& params = {});

struct SegmentationParams {
  int grabcut_iterations = 4;
  int margin_px = 24;  // GrabCut runs on the box round the pixels not sure background, this much wider
};

// The garment mask (0/255) of `rgb`: within `region` (non-zero pixels; the rest is background), pixels at
// least as likely as `background.typical_log_likelihood` are sure background, those below
// `unlikely_log_likelihood` sure garment, the others unknown; GrabCut decides. All background when no pixel
// is sure garment. Throws weft::Error for mismatched sizes.
Image<std::uint8_t> segment_garment(ConstImageView<std::uint8_t> rgb, ConstImageView<std::uint8_t> region,
                                    const ColourMixture& background, const SegmentationParams& params = {});

}  // namespace weft::folding
