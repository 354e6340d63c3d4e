// Depth, colour and grey images on disk (PNG and TIFF through OpenCV's imgcodecs) as weft planar images.
#pragma once

#include <cstdint>
#include <string>

#include "weft/core/image.hpp"

namespace weft::io {

// A 16-bit, single-channel PNG or TIFF depth image in raw sensor units (mm for Kinect and CloPeMa, 1/5000 m
// for TUM). 8-bit, colour, float, empty, truncated and unreadable files are rejected with ErrorCode::bad_file.
Image<std::uint16_t> read_depth(const std::string& path);

// Writes one 16-bit plane as a PNG, whatever the path's extension says.
void write_depth_png(const std::string& path, ConstImageView<std::uint16_t> depth);

// An 8-bit, 3-channel PNG or TIFF as three planes in R, G, B order. Grey, alpha and 16-bit files are
// rejected: converting them would invent or drop information the caller did not ask to lose.
Image<std::uint8_t> read_color(const std::string& path);

// Writes three 8-bit planes (R, G, B) as an RGB PNG.
void write_color_png(const std::string& path, ConstImageView<std::uint8_t> rgb);

// An 8-bit grey PNG or TIFF as one plane. A 3- or 4-channel file is accepted only when R = G = B at every
// pixel (grey stored as colour, as scikit-image's bw_text.png and horse.png are); its alpha channel, if any,
// is dropped, not composited. Real colour is rejected rather than mixed down by a luminance formula.
Image<std::uint8_t> read_gray(const std::string& path);

// Writes one 8-bit plane as a grey PNG.
void write_gray_png(const std::string& path, ConstImageView<std::uint8_t> gray);

}  // namespace weft::io
