// Normal-based edge detection (seed 004, §IV-A.1, after Ückermann et al.): the first step of finding a
// garment's opening. Depth is smoothed over time and space, every pixel gets the normal of the plane through
// itself and two neighbours, and a pixel is an edge where its normal disagrees with its 8-neighbourhood.
//
// The function, exactly, all in IEEE float (no FMA contraction, correctly rounded / and sqrt). A depth z is
// valid when 0 < z < +inf (NaN, 0, negatives and inf are holes); a pixel outside the image is invalid.
//  1. Temporal: t = (Σ valid z_i) / n over the frames i = 0 … k−1 in that order, n the count of valid ones;
//     invalid (NaN) when n = 0.
//  2. Spatial: where t is valid, s = (Σ valid t) / n over the (2r+1)² window, rows top to bottom and each
//     row left to right; NaN where t is NaN (holes are not filled).
//  3. Points: P(u, v) = (((u − cx)·s)·ifx, ((v − cy)·s)·ify, s) with ifx = 1/fx and ify = 1/fy rounded to
//     float once, u and v the pixel's column and row as floats.
//  4. Normals: a = P(u+1, v) − P(u, v), b = P(u, v+1) − P(u, v), m = a × b (each component one product minus
//     another), ℓ² = (mx² + my²) + mz²; the normal is m / √ℓ² where 0 < ℓ² < +inf, else invalid.
//  5. Edges: for a valid normal n, the sum of (nx·qx + ny·qy) + nz·qz over the valid normals q of its 8
//     neighbours (rows top to bottom, left to right), and their count c; the pixel is an edge when c > 0
//     and sum / c < threshold. Everything else, invalid pixels included, is background.
// Since every backend performs these float operations in this order, the edge images are bit-identical:
// ties at the threshold fall the same way everywhere.
#pragma once

#include <cstdint>

#include "weft/core/camera.hpp"
#include "weft/core/image.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::normal_edges {

// Value of an edge pixel in the output (0 elsewhere), as Zhang-Suen thinning and OpenCV expect.
inline constexpr std::uint8_t edge_value = 255;
inline constexpr int max_spatial_radius = 8;
inline constexpr int max_frames = 64;

struct Params {
  int spatial_radius = 1;  // r: the spatial box is (2r+1)² pixels
  // The mean cosine below which a pixel is an edge: 0.95 ≈ 18° between neighbouring normals, well above the
  // 2–3° of a 5 cm tube seen from 1 m at 2 mm a pixel and below the grazing normals at a depth jump.
  float threshold = 0.95f;
};

// `frames`: the last k depth frames in metres, one plane each (k = frames.planes, oldest first or in any
// fixed order), `camera` their intrinsics (width and height equal to the frames'). Writes 0 / edge_value
// into `edges` (one plane, the frames' size). Throws weft::Error(invalid_argument) for an empty input, more
// than max_frames planes, bad intrinsics, a radius outside [0, max_spatial_radius] or a non-finite
// threshold, and weft::Error(size_mismatch) when the camera or the output differs in size.
void detect(ConstImageView<float> frames, const CameraIntrinsics& camera, const Params& params,
            ImageView<std::uint8_t> edges, const ExecutionContext& ctx = {});

// Allocates the edge image and detects into it.
Image<std::uint8_t> detect(ConstImageView<float> frames, const CameraIntrinsics& camera, const Params& params,
                           const ExecutionContext& ctx = {});

// The float constants of step 3, as every backend computes them.
struct FloatCamera {
  float cx, cy, inv_fx, inv_fy;
};
inline FloatCamera float_camera(const CameraIntrinsics& camera) {
  return {static_cast<float>(camera.cx), static_cast<float>(camera.cy), 1.0f / static_cast<float>(camera.fx),
          1.0f / static_cast<float>(camera.fy)};
}

}  // namespace weft::normal_edges
