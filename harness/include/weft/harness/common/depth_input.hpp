// Depth frames for profiling and the loop report: a real recorded frame, or a generated one when none is
// given or found.
#pragma once

#include <cstdint>
#include <string>

#include "weft/core/image.hpp"

namespace weft::harness {

struct DepthInput {
  Image<std::uint16_t> depth;  // millimetres, 0 = no reading
  std::string description;     // the file it came from, or how it was generated
};

// The folder of recorded frames: $WEFT_DATA_DIR, else ../shared/data next to the source tree.
std::string data_dir();

// `path` empty: the CloPeMa frame data_dir()/clopema/cloD01158.png (a polo shirt on a table, 640×480), or a
// generated frame when that file is absent; "synthetic": a generated frame; otherwise the 16-bit depth file
// (weft::Error(bad_file) if unreadable). width/height > 0 resample it (nearest neighbour) to that size.
DepthInput load_depth_input(const std::string& path, int width, int height, std::uint64_t seed);

// A generated frame: a table 1.1 m from the camera with a garment-like heap of smooth folds on it (its
// heights from `seed`) and a few missing readings along fold edges, as structured-light sensors drop them.
Image<std::uint16_t> synthetic_depth(int width, int height, std::uint64_t seed);

// Depth in metres as one float plane, missing readings as 0 (float input to integral images must be finite).
Image<float> depth_metres(ConstImageView<std::uint16_t> depth, double depth_scale_m = 0.001);

// The frame turned upside down, as the pick-up stage sees a pile: height above the deepest reading (metres,
// deepest reading − depth), missing readings NaN. The ridge filter's input.
Image<float> depth_heights(ConstImageView<std::uint16_t> depth);

// The frame in metres `frames` times, one plane each, each with its own ±1 mm of uniform noise (seeded) where
// there is a reading (0 stays a hole): what normal-based edges smooth over time.
Image<float> noisy_depth_sequence(ConstImageView<std::uint16_t> depth, int frames, std::uint64_t seed);

}  // namespace weft::harness
