// Zhang-Suen thinning (T. Y. Zhang and C. Y. Suen, "A fast parallel algorithm for thinning digital
// patterns", CACM 27(3), 1984): the skeletonization step of the coat-check paper (seed 004, §IV-A.2),
// which turns the edge image into the 8-connected curves that the contour graph is built from.
//
// The function, exactly. Foreground is every non-zero input pixel; pixels outside the image are background
// (as if the image had a one-pixel frame of zeros), so border pixels are thinned like any other. With the
// neighbours of a foreground pixel P1 named as in the paper,
//     P9 P2 P3
//     P8 P1 P4
//     P7 P6 P5
// B(P1) = P2 + … + P9 and A(P1) = the number of 0→1 transitions in the circular sequence P2, P3, …, P9, P2.
// Sub-iteration 1 deletes P1 when 2 ≤ B ≤ 6, A = 1, P2·P4·P6 = 0 and P4·P6·P8 = 0 (south-east boundary
// points and north-west corners); sub-iteration 2 deletes P1 when 2 ≤ B ≤ 6, A = 1, P2·P4·P8 = 0 and
// P2·P6·P8 = 0. Each sub-iteration is a parallel update: every decision reads the image as it was when the
// sub-iteration began. An iteration is sub-iteration 1 then 2; iterations repeat until one deletes nothing.
//
// Because the update is defined on the previous state only, every backend and every thread count gives the
// same bits. cv::ximgproc::thinning(THINNING_ZHANGSUEN) uses the same conditions but never deletes pixels
// on the image border; on an image whose border is background the two agree exactly (tests/peer/).
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::zhang_suen {

// Value of a skeleton pixel in the output (0 elsewhere): viewable as a PNG, and the same as OpenCV's.
inline constexpr std::uint8_t skeleton_value = 255;

// Thins `binary` (one plane, non-empty) into `skeleton` (same width and height, one plane; 0 or
// skeleton_value). `skeleton` may be the same pixels as `binary`. Returns the number of iterations that
// deleted at least one pixel (0 when the input is already thin). Throws weft::Error(invalid_argument) for
// an empty or multi-plane input and weft::Error(size_mismatch) for an output of another size.
int thin(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton, const ExecutionContext& ctx = {});

// Allocates the skeleton and thins into it.
Image<std::uint8_t> thin(ConstImageView<std::uint8_t> binary, const ExecutionContext& ctx = {});

}  // namespace weft::zhang_suen
