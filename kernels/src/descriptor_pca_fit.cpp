// Fitting the FINDDD PCA on a seeded sample of valid descriptors (weft/kernels/descriptor_pca.hpp).
#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "weft/core/error.hpp"
#include "weft/kernels/descriptor_pca.hpp"

namespace weft::finddd {
namespace {

// splitmix64: a seeded stream with the same bits on every platform (std::uniform_int_distribution has none).
std::uint64_t next_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::vector<std::size_t> valid_pixels(const DescriptorImage& d) {
  std::vector<std::size_t> pixels;
  for (int y = 0; y < d.valid.height(); ++y) {
    for (int x = 0; x < d.valid.width(); ++x) {
      if (d.valid.at(x, y) != 0) pixels.push_back(static_cast<std::size_t>(y) * d.valid.width() + x);
    }
  }
  return pixels;
}

Eigen::MatrixXd draw_sample(const DescriptorImage& d, const std::vector<std::size_t>& pixels, const PcaFitParams& fit) {
  Eigen::MatrixXd sample(fit.samples, d.descriptors.planes());
  std::uint64_t state = fit.seed;
  for (int i = 0; i < fit.samples; ++i) {
    const auto pick = static_cast<std::size_t>(next_random(state) % pixels.size());  // bias < size / 2^64
    const int x = static_cast<int>(pixels[pick] % d.valid.width()),
              y = static_cast<int>(pixels[pick] / d.valid.width());
    for (int j = 0; j < sample.cols(); ++j) sample(i, j) = d.descriptors.at(x, y, j);
  }
  return sample;
}

// An eigenvector's sign is arbitrary; fixing it makes saved models comparable and projections repeatable.
void fix_sign(Eigen::Ref<Eigen::VectorXd> axis) {
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  if (axis(largest) < 0) axis = -axis;
}

}  // namespace

Pca fit_pca(const DescriptorImage& d, const Params& params, const PcaFitParams& fit) {
  const int length = params.descriptor_length();
  require(d.descriptors.planes() == length, ErrorCode::size_mismatch,
          "PCA fit: descriptors have " + std::to_string(d.descriptors.planes()) + " planes, the parameters give " +
              std::to_string(length));
  require(fit.dimensions >= 1 && fit.dimensions <= length, ErrorCode::invalid_argument,
          "PCA dimensions " + std::to_string(fit.dimensions) + " outside 1.." + std::to_string(length));
  require(fit.samples >= 2, ErrorCode::invalid_argument, "PCA fit needs at least 2 samples");
  const std::vector<std::size_t> pixels = valid_pixels(d);
  require(pixels.size() >= 2, ErrorCode::invalid_argument,
          "PCA fit: " + std::to_string(pixels.size()) + " valid descriptors (need at least 2)");

  const Eigen::MatrixXd sample = draw_sample(d, pixels, fit);
  const Eigen::RowVectorXd mean = sample.colwise().mean();
  const Eigen::MatrixXd centred = sample.rowwise() - mean;
  const Eigen::MatrixXd covariance = (centred.transpose() * centred) / static_cast<double>(fit.samples - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  require(solver.info() == Eigen::Success, ErrorCode::invalid_argument, "PCA fit: the eigensolver did not converge");

  Pca pca;
  pca.descriptor_params = params;
  pca.dimensions = fit.dimensions;
  pca.mean.assign(mean.data(), mean.data() + length);
  for (int k = 0; k < fit.dimensions; ++k) {
    const Eigen::Index column = length - 1 - k;  // eigenvalues come in increasing order
    Eigen::VectorXd axis = solver.eigenvectors().col(column);
    fix_sign(axis);
    for (int j = 0; j < length; ++j) pca.components.push_back(static_cast<float>(axis(j)));
    pca.variances.push_back(std::max(0.0, solver.eigenvalues()(column)));
  }
  return pca;
}

}  // namespace weft::finddd
