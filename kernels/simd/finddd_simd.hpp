// simd backend of FINDDD: per-target row kernels for the vote planes and the descriptors, and the
// multi-threaded schedule around them (rows shared among threads; every value is computed independently).
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd_target.hpp"
#include "weft/core/image.hpp"
#include "weft/core/orientation_bins.hpp"
#include "weft/core/support_grid.hpp"

namespace weft::simd {

// One row of vote planes: the bins' centres as xyz triples, soft (eq. 12) or hard votes.
struct VoteRow {
  const float* nx;
  const float* ny;
  const float* nz;
  int width;
  const float* centres;  // 3 · bins
  float spacing;
  int bins;
  bool soft_voting;
  std::uint8_t* votes;  // plane b at votes + b · vote_plane_stride
  std::ptrdiff_t vote_plane_stride;
  float* scratch_u;  // width floats each, owned by the caller
  float* scratch_best;
};

// One row of descriptors, `count` output pixels whose support squares fit the region.
struct DescribeRow {
  const std::int32_t* table;
  std::ptrdiff_t table_row_stride;
  std::ptrdiff_t table_plane_stride;
  int bins;
  const int* edges;  // cells_per_side + 1 offsets inside the support square
  int cells_per_side;
  int top;   // table row of the support squares' top edge
  int left;  // table column of the first pixel's support left edge
  int count;
  const float* nx;  // the centre normals of the `count` pixels
  const float* ny;
  const float* nz;
  std::int32_t* scratch_total;  // count values each, owned by the caller
  float* scratch_inverse;
  float* descriptors;                 // first pixel of plane 0 of the float output, or null
  std::uint8_t* compact_descriptors;  // the same for the compact output (exactly one of the two is set)
  std::ptrdiff_t descriptor_plane_stride;
  std::uint8_t* valid;
};

struct FindddRowKernels {
  void (*votes)(const VoteRow& row);
  void (*describe)(const DescribeRow& row);
};

namespace sse4_2 {
FindddRowKernels finddd_row_kernels();
}
namespace avx2 {
FindddRowKernels finddd_row_kernels();
}
namespace avx512 {
FindddRowKernels finddd_row_kernels();
}

// The backend entries: the reference's values (weft/reference/finddd.hpp), bit for bit, on up to `threads`
// threads.
void finddd_votes(ConstImageView<float> normals, const finddd::OrientationBins& bins, bool soft_voting,
                  ImageView<std::uint8_t> votes, int threads);
void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<float> descriptors, ImageView<std::uint8_t> valid,
                     int threads);
void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<std::uint8_t> descriptors, ImageView<std::uint8_t> valid,
                     int threads);

}  // namespace weft::simd
