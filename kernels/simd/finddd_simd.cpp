// The simd FINDDD schedule: which target's row kernels run, and rows shared among OpenMP threads. Every
// output value depends on its own pixel only, so the thread count cannot change a bit.
#include "finddd_simd.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "weft/core/error.hpp"

namespace weft::simd {
namespace {

FindddRowKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::finddd_row_kernels, avx2::finddd_row_kernels, avx512::finddd_row_kernels);
}

std::vector<float> packed_centres(const finddd::OrientationBins& bins) {
  std::vector<float> xyz;
  for (const auto& c : bins.centres) xyz.insert(xyz.end(), c.begin(), c.end());
  return xyz;
}

// What an invalid pixel holds: NaN in the float output, 0 in the compact one.
float invalid_value(float) { return std::numeric_limits<float>::quiet_NaN(); }
std::uint8_t invalid_value(std::uint8_t) { return 0; }

// Pixels [begin, end) of output row j get the invalid value in every plane and are marked invalid.
template <class T>
void mark_invalid(ImageView<T> descriptors, ImageView<std::uint8_t> valid, int j, int begin, int end) {
  if (begin >= end) return;
  for (int p = 0; p < descriptors.planes; ++p) {
    std::fill(descriptors.row(j, p) + begin, descriptors.row(j, p) + end, invalid_value(T{}));
  }
  std::fill(valid.row(j) + begin, valid.row(j) + end, std::uint8_t{0});
}

// The output columns [first, last) whose support squares fit the region horizontally.
struct FittingColumns {
  int first, last;
};
FittingColumns fitting_columns(int region_width, const finddd::SupportGrid& grid, int origin_x, int out_width) {
  const int first = std::clamp(grid.half() - origin_x, 0, out_width);
  const int last = std::clamp(region_width - grid.support_side + grid.half() - origin_x + 1, first, out_width);
  return {first, last};
}

// Row j's first output pixel from `column` on, for the output type that is set (DescribeRow's two pointers).
float* float_row(ImageView<float> d, int j, int column) { return d.row(j, 0) + column; }
float* float_row(ImageView<std::uint8_t>, int, int) { return nullptr; }
std::uint8_t* compact_row(ImageView<float>, int, int) { return nullptr; }
std::uint8_t* compact_row(ImageView<std::uint8_t> d, int j, int column) { return d.row(j, 0) + column; }

template <class T>
void describe_rows(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                   int origin_x, int origin_y, ImageView<T> descriptors, ImageView<std::uint8_t> valid, int threads) {
  const FindddRowKernels k = kernels_for_this_cpu();
  std::vector<int> edges;
  for (int i = 0; i <= grid.cells_per_side; ++i) edges.push_back(grid.edge(i));
  const FittingColumns columns = fitting_columns(normals.width, grid, origin_x, descriptors.width);
  const int count = columns.last - columns.first;
#pragma omp parallel num_threads(std::max(1, threads))
  {
    std::vector<std::int32_t> totals(std::max(count, 1));
    std::vector<float> inverse(std::max(count, 1));
#pragma omp for schedule(static)
    for (int j = 0; j < descriptors.height; ++j) {
      const int y = origin_y + j, top = y - grid.half();
      if (top < 0 || top + grid.support_side > normals.height || count == 0) {
        mark_invalid(descriptors, valid, j, 0, descriptors.width);
        continue;
      }
      mark_invalid(descriptors, valid, j, 0, columns.first);
      mark_invalid(descriptors, valid, j, columns.last, descriptors.width);
      const int x = origin_x + columns.first;
      const DescribeRow row{table.data,
                            table.row_stride,
                            table.plane_stride,
                            table.planes,
                            edges.data(),
                            grid.cells_per_side,
                            top,
                            x - grid.half(),
                            count,
                            normals.row(y, 0) + x,
                            normals.row(y, 1) + x,
                            normals.row(y, 2) + x,
                            totals.data(),
                            inverse.data(),
                            float_row(descriptors, j, columns.first),
                            compact_row(descriptors, j, columns.first),
                            descriptors.plane_stride,
                            valid.row(j) + columns.first};
      k.describe(row);
    }
  }
}

}  // namespace

void finddd_votes(ConstImageView<float> normals, const finddd::OrientationBins& bins, bool soft_voting,
                  ImageView<std::uint8_t> votes, int threads) {
  const FindddRowKernels k = kernels_for_this_cpu();
  const std::vector<float> centres = packed_centres(bins);
#pragma omp parallel num_threads(std::max(1, threads))
  {
    std::vector<float> scratch(3 * static_cast<std::size_t>(normals.width));
#pragma omp for schedule(static)
    for (int y = 0; y < normals.height; ++y) {
      const VoteRow row{normals.row(y, 0), normals.row(y, 1),  normals.row(y, 2), normals.width,
                        centres.data(),    bins.spacing,       bins.count(),      soft_voting,
                        votes.row(y),      votes.plane_stride, scratch.data(),    scratch.data() + normals.width};
      k.votes(row);
    }
  }
}

void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<float> descriptors, ImageView<std::uint8_t> valid,
                     int threads) {
  describe_rows(table, normals, grid, origin_x, origin_y, descriptors, valid, threads);
}

void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<std::uint8_t> descriptors, ImageView<std::uint8_t> valid,
                     int threads) {
  describe_rows(table, normals, grid, origin_x, origin_y, descriptors, valid, threads);
}

}  // namespace weft::simd
