// Texture segmentation of the pile (seed 002 §III-C): Gabor filter-bank magnitudes over several
// wavelengths and orientations as the pixel features of Felzenszwalb–Huttenlocher graph segmentation
// (OpenCV contrib's ximgproc::segmentation::GraphSegmentation, which takes any number of channels).
#pragma once

#include <cstdint>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::engine {

struct TextureSegmentationParams {
  // Garments are tens of centimetres across, so texture is segmented at a quarter of the frame's size
  // (measured: at half size the Gabor bank alone took most of the pick-up budget).
  std::vector<double> wavelengths_px{3.0, 6.0, 12.0};  // Gabor wavelengths at the working resolution
  int orientations = 4;                                // evenly spaced over 180°
  double working_scale = 0.25;                         // features and graph at this fraction of the size
  double graph_sigma = 0.5;                            // FH pre-smoothing
  float graph_k = 400.0f;                              // FH scale: larger gives larger regions
  int min_region_px = 60;                              // at the working resolution
};

struct Segmentation {
  Image<std::int32_t> labels;  // full resolution, 0 … count − 1
  int count = 0;
};

// Segments `intensity` (one plane; NaN counts as 0). The intensity is rescaled to [0, 255] first so the
// FH scale does not depend on its unit (grey levels or metres of height). Throws weft::Error for an empty
// input or parameters out of range. The Gabor bank runs on resolved_threads(ctx) threads (the labels do not
// depend on how many).
Segmentation segment_texture(ConstImageView<float> intensity, const TextureSegmentationParams& params = {},
                             const ExecutionContext& ctx = {});

}  // namespace weft::engine
