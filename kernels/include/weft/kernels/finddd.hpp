// Dense FINDDD descriptors (seed 000 §5): normal-orientation histograms over a g×g grid of sub-regions of
// a support square, soft-voted into bins on the half sphere (eq. 12), summed with integral images (§5.2) and
// L1-normalized once over the whole descriptor.
//
// The function, exactly, for a normal image N (planes 0–2 nx, ny, nz: unit normals facing the camera, z ≤ 0,
// as weft/kernels/normals.hpp writes them; NaN = no normal; further planes are ignored) and Params p:
//  1. every pixel casts o quantized votes q_b ∈ [0, 255] (orientation_bins.hpp: normal_votes); NaN normals
//     cast none;
//  2. the votes of each bin are summed over each sub-region (cell) of the pixel's support square
//     (support_grid.hpp) with uint8 → int32 integral images (weft::integral::compute, o planes in one
//     call), so every sum H[c][b] is an exact integer;
//  3. T = Σ_c Σ_b H[c][b]; where the support square fits the image, the centre normal is finite and T > 0,
//     the pixel is valid and descriptor value (c, b) is (float)H[c][b] · (1.0f / (float)T) in IEEE single
//     precision; elsewhere it is NaN and the pixel is invalid.
// Every backend performs exactly these operations, so results are bit-identical across backends, SIMD
// targets and thread counts. The L1 norm of a valid descriptor is 1 within a few float roundings.
//
// Compact output (the _compact entry points): the same descriptors as uint8, 4× less memory to write (the
// o = 13 float image of a 640×480 frame is 255 MB and its write is memory-bound, bench_results/README.md).
// Value (c, b) of a valid pixel is, in IEEE single precision, q = (float)H[c][b] · (S / (float)T) with
// S = compact_scale(g) (weft/core/compact_descriptor.hpp), then u = (uint8)(int)min(q + 0.5f, 255.0f): round half up,
// saturating at 255. An invalid pixel is all 0 (the mask tells). S = 255·max(1, g²/2) spends the 8 bits on the range a
// value really takes: a uniform cell holds 1/g² of the descriptor, so u saturates only where one bin of one cell holds
// more than twice that (in practice only next to NaN holes or for tiny cells); for g = 1 a value never exceeds 1 and
// never saturates. Bound, checked in tests/unit/finddd_test.cpp: where u < 255, |u / S − v| ≤ 0.5 / S + 1e-6 against
// the float value v (1/4080 ≈ 2.5e-4 for g = 4, 8× finer than round(255·v)); where u = 255, v ≥ 254.5 / S − 1e-6.
//
// Layout: the descriptor image has g²·o planes; plane c·o + b holds bin b of cell c = cy·g + cx (cells row by
// row from the top-left). The validity mask holds 1 for a valid pixel and 0 otherwise.
#pragma once

#include <cstdint>
#include <vector>

#include "weft/core/compact_descriptor.hpp"
#include "weft/core/image.hpp"
#include "weft/core/orientation_bins.hpp"
#include "weft/core/support_grid.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::finddd {

struct Params {
  int orientation_bins = 13;  // o: one of supported_bin_counts()
  int support_side = 43;      // s, pixels: at least cells_per_side, at most max_support_side
  int cells_per_side = 4;     // g: 1 … max_cells_per_side
  bool soft_voting = true;    // eq. (12); false: hard votes into the nearest bin (Table 3's sv = F)

  SupportGrid grid() const { return {support_side, cells_per_side}; }
  int descriptor_length() const { return cells_per_side * cells_per_side * orientation_bins; }
};

// Bounds that keep every sum within int32: a support total is at most s²·o·255 < 2^31.
inline constexpr int max_support_side = 255;
inline constexpr int max_cells_per_side = 16;

// Pixels x0 ≤ x < x1, y0 ≤ y < y1.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

struct DescriptorImage {
  Image<float> descriptors;   // width × height × descriptor_length planes (layout above)
  Image<std::uint8_t> valid;  // width × height, 1 = valid
};

struct CompactDescriptorImage {
  Image<std::uint8_t> descriptors;  // width × height × descriptor_length planes, u as above
  Image<std::uint8_t> valid;        // width × height, 1 = valid
};

// Errors (weft::Error): a normal image with fewer than 3 planes or smaller than the support square, unsupported
// Params, a box not inside the image, outputs of the wrong size, and a region whose normals cast no vote at
// all (an all-NaN frame).

// Every pixel of the frame.
DescriptorImage compute_dense(ConstImageView<float> normals, const Params& params, const ExecutionContext& ctx = {});

// The pixels inside `box` only (the lapel search needs only the collar box): output pixel (i, j) is frame
// pixel (box.x0 + i, box.y0 + j), with the same values a dense call gives there. Votes and sums are computed
// for the box grown by the support square only.
DescriptorImage compute_in_box(ConstImageView<float> normals, const PixelBox& box, const Params& params,
                               const ExecutionContext& ctx = {});
// The same into caller-owned outputs (box-sized; descriptors with descriptor_length planes).
void compute_in_box(ConstImageView<float> normals, const PixelBox& box, const Params& params,
                    ImageView<float> descriptors, ImageView<std::uint8_t> valid, const ExecutionContext& ctx = {});

// The compact (uint8) output of the same pixels: compute_dense / compute_in_box with values as the header's
// "Compact output" states; same errors.
CompactDescriptorImage compute_dense_compact(ConstImageView<float> normals, const Params& params,
                                             const ExecutionContext& ctx = {});
CompactDescriptorImage compute_in_box_compact(ConstImageView<float> normals, const PixelBox& box, const Params& params,
                                              const ExecutionContext& ctx = {});
void compute_in_box(ConstImageView<float> normals, const PixelBox& box, const Params& params,
                    ImageView<std::uint8_t> descriptors, ImageView<std::uint8_t> valid,
                    const ExecutionContext& ctx = {});

struct PixelPoint {
  int x = 0, y = 0;
};

struct PointDescriptors {
  std::vector<float> values;        // points × descriptor_length, one descriptor after another
  std::vector<std::uint8_t> valid;  // per point
};

// Descriptors at a list of frame pixels (each inside the frame, else weft::Error), equal to the dense
// image's values at those pixels. Votes and sums run in the chosen backend over the bounding box of the
// points' support squares; each point's 16·o values are then gathered with the reference's arithmetic.
PointDescriptors compute_at_points(ConstImageView<float> normals, const std::vector<PixelPoint>& points,
                                   const Params& params, const ExecutionContext& ctx = {});

}  // namespace weft::finddd
