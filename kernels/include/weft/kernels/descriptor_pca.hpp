// PCA compression of FINDDD descriptors to FPFH's 33 dimensions (seed 000 §5.3: the eigenvalue energy of
// FINDDD descriptors is almost zero by the fiftieth, and "FINDDD 33" keeps or improves recognition).
//
// The function. A Pca holds the mean m (L = 16·o values) and the d leading principal axes W (d × L, unit rows,
// by decreasing variance). For a valid pixel with descriptor x, output plane k is
//     y_k = (float) Σ_j W_kj · (x_j − m_j)      (the reference sums in double, j ascending)
// and every plane is NaN at an invalid pixel. The fast path (any backend but reference) is one float GEMM
// Y = W·X − W·m over the descriptor image (Eigen), in fixed 1024-pixel column blocks, so its bits do not depend
// on the thread count. Its bound against the reference, per value:
//     |y_fast − y_ref| ≤ (L + 2) · 2⁻²³ · Σ_j |W_kj| · (|x_j| + |m_j|)
// (the classic γ_L bound of a float dot product, plus the rounding of W·m and of the subtraction; 2⁻²³ is twice
// float's unit roundoff, a factor 2 of margin).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/kernels/backend.hpp"
#include "weft/kernels/finddd.hpp"

namespace weft::finddd {

struct Pca {
  Params descriptor_params;       // the FINDDD parameters the descriptors were computed with
  int dimensions = 0;             // d
  std::vector<float> mean;        // L = descriptor_params.descriptor_length()
  std::vector<float> components;  // d × L, row k = axis k
  std::vector<double> variances;  // d eigenvalues, decreasing
  int input_length() const { return descriptor_params.descriptor_length(); }
};

inline constexpr int pca_file_version = 1;

struct PcaFitParams {
  int dimensions = 33;     // FPFH's length, as the paper's FINDDD 33
  int samples = 20000;     // valid descriptors drawn (uniformly, with replacement) to fit on
  std::uint64_t seed = 1;  // the same seed and descriptors give the same bits
};

// Mean and covariance in double over the drawn sample, then Eigen's SelfAdjointEigenSolver; each axis's sign
// makes its largest-magnitude entry positive. weft::Error: dimensions outside 1 … L, samples < 2, descriptors
// whose plane count is not params' descriptor length, or fewer than 2 valid descriptors.
Pca fit_pca(const DescriptorImage& descriptors, const Params& params, const PcaFitParams& fit = {});

// A versioned binary file: magic "WEFTPCA\0", the version, the FINDDD parameters, d, the mean, the axes, the
// variances and an FNV-1a checksum of everything before it. load_pca throws weft::Error(bad_file) for a missing,
// truncated, corrupt or wrong-version file, naming what is wrong.
void save_pca(const Pca& pca, const std::string& path);
Pca load_pca(const std::string& path);

// d-plane image of projected descriptors (NaN at invalid pixels). weft::Error(size_mismatch) when the planes
// are not pca.input_length() or the outputs differ in size.
Image<float> project(const DescriptorImage& descriptors, const Pca& pca, const ExecutionContext& ctx = {});
void project(ConstImageView<float> descriptors, ConstImageView<std::uint8_t> valid, const Pca& pca,
             ImageView<float> projected, const ExecutionContext& ctx = {});

// The per-value bound above, for pixel (x, y) and plane k of a valid pixel (tests use it).
double projection_bound(ConstImageView<float> descriptors, const Pca& pca, int x, int y, int k);

}  // namespace weft::finddd
