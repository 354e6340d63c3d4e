// Projecting FINDDD descriptors onto their PCA axes: the reference loop, or one float GEMM per fixed block of
// pixels (Eigen), blocks spread over threads (weft/kernels/descriptor_pca.hpp).
// Eigen's own threading would split a block's product differently per thread count; weft threads the blocks.
#define EIGEN_DONT_PARALLELIZE
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/descriptor_pca.hpp"
#include "weft/reference/descriptor_pca.hpp"

namespace weft::finddd {
namespace {

constexpr std::ptrdiff_t block_pixels = 1024;  // a fixed block width keeps Eigen's blocking, hence the bits, fixed

using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Strided = Eigen::Map<const RowMajor, 0, Eigen::OuterStride<>>;
using StridedOut = Eigen::Map<RowMajor, 0, Eigen::OuterStride<>>;

// The GEMM path reads each plane as one row of pixels; other layouts take the reference loop.
bool packed(ConstImageView<float> v) { return v.row_stride == v.width; }

struct Gemm {
  Eigen::Map<const RowMajor> axes;  // d × L
  Eigen::VectorXf offset;           // W·m, summed in double, rounded once
};

Gemm gemm_of(const Pca& pca) {
  Gemm g{Eigen::Map<const RowMajor>(pca.components.data(), pca.dimensions, pca.input_length()),
         Eigen::VectorXf(pca.dimensions)};
  for (int k = 0; k < pca.dimensions; ++k) {
    double sum = 0;
    for (int j = 0; j < pca.input_length(); ++j)
      sum += static_cast<double>(g.axes(k, j)) * pca.mean[static_cast<std::size_t>(j)];
    g.offset(k) = static_cast<float>(sum);
  }
  return g;
}

// One block [first, first + block_pixels) of the flattened pixels; the last, shorter block is padded with zeros
// into scratch so that every pixel sees the same product as in a full block.
void project_block(ConstImageView<float> in, const Gemm& g, std::ptrdiff_t first, std::ptrdiff_t pixels,
                   ImageView<float> out) {
  const std::ptrdiff_t n = std::min(block_pixels, pixels - first);
  RowMajor block_in;
  const float* in_data = in.data + first;
  std::ptrdiff_t in_stride = in.plane_stride;
  if (n < block_pixels) {
    block_in = RowMajor::Zero(in.planes, block_pixels);
    for (int j = 0; j < in.planes; ++j) std::copy_n(in.data + j * in.plane_stride + first, n, &block_in(j, 0));
    in_data = block_in.data();
    in_stride = block_pixels;
  }
  const Strided x(in_data, in.planes, block_pixels, Eigen::OuterStride<>(in_stride));
  RowMajor y = g.axes * x;
  y.colwise() -= g.offset;
  StridedOut(out.data + first, out.planes, n, Eigen::OuterStride<>(out.plane_stride)) = y.leftCols(n);
}

void mask_invalid(ConstImageView<std::uint8_t> valid, ImageView<float> out) {
  for (int y = 0; y < valid.height; ++y) {
    for (int x = 0; x < valid.width; ++x) {
      if (valid.at(x, y) != 0) continue;
      for (int k = 0; k < out.planes; ++k) out.at(x, y, k) = std::numeric_limits<float>::quiet_NaN();
    }
  }
}

void project_gemm(ConstImageView<float> in, ConstImageView<std::uint8_t> valid, const Pca& pca, ImageView<float> out,
                  int threads) {
  const Gemm g = gemm_of(pca);
  const std::ptrdiff_t pixels = static_cast<std::ptrdiff_t>(in.pixel_count());
  const std::ptrdiff_t blocks = (pixels + block_pixels - 1) / block_pixels;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::ptrdiff_t b = 0; b < blocks; ++b) project_block(in, g, b * block_pixels, pixels, out);
  mask_invalid(valid, out);
}

void validate(ConstImageView<float> in, ConstImageView<std::uint8_t> valid, const Pca& pca, ImageView<float> out) {
  require(pca.dimensions >= 1 && pca.mean.size() == static_cast<std::size_t>(pca.input_length()) &&
              pca.components.size() == static_cast<std::size_t>(pca.dimensions) * pca.mean.size(),
          ErrorCode::size_mismatch, "PCA with inconsistent sizes");
  require(!in.empty() && in.planes == pca.input_length(), ErrorCode::size_mismatch,
          "PCA projection: descriptors have " + std::to_string(in.planes) + " planes, the PCA expects " +
              std::to_string(pca.input_length()));
  require(valid.width == in.width && valid.height == in.height && out.width == in.width && out.height == in.height &&
              out.planes == pca.dimensions,
          ErrorCode::size_mismatch,
          "PCA projection: mask and output must be " + std::to_string(in.width) + "x" + std::to_string(in.height) +
              " with " + std::to_string(pca.dimensions) + " output planes");
}

}  // namespace

void project(ConstImageView<float> descriptors, ConstImageView<std::uint8_t> valid, const Pca& pca,
             ImageView<float> projected, const ExecutionContext& ctx) {
  validate(descriptors, valid, pca, projected);
  const trace::Scope scope("finddd_pca_project", "kernel");
  const bool reference = ctx.backend && *ctx.backend == Backend::reference;
  if (reference || !packed(descriptors) || !packed(projected)) {
    reference::project_pca(descriptors, valid, pca.mean.data(), pca.components.data(), pca.dimensions, projected);
    return;
  }
  project_gemm(descriptors, valid, pca, projected, resolved_threads(ctx));
}

Image<float> project(const DescriptorImage& d, const Pca& pca, const ExecutionContext& ctx) {
  Image<float> out(d.descriptors.width(), d.descriptors.height(), std::max(1, pca.dimensions));
  project(d.descriptors.view(), d.valid.view(), pca, out.view(), ctx);
  return out;
}

double projection_bound(ConstImageView<float> descriptors, const Pca& pca, int x, int y, int k) {
  const int length = pca.input_length();
  double magnitude = 0;
  for (int j = 0; j < length; ++j) {
    magnitude +=
        std::abs(static_cast<double>(pca.components[static_cast<std::size_t>(k * length + j)])) *
        (std::abs(static_cast<double>(descriptors.at(x, y, j))) + std::abs(pca.mean[static_cast<std::size_t>(j)]));
  }
  return (length + 2) * std::ldexp(1.0, -23) * magnitude;
}

}  // namespace weft::finddd
