// Loading, generating and resampling depth frames (depth_input.hpp).
#include "weft/harness/common/depth_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "weft/core/error.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/io/image_io.hpp"

namespace weft::harness {
namespace {

Image<std::uint16_t> resample(const Image<std::uint16_t>& src, int width, int height) {
  Image<std::uint16_t> out(width, height);
  for (int y = 0; y < height; ++y) {
    const int sy = static_cast<int>(static_cast<long>(y) * src.height() / height);
    for (int x = 0; x < width; ++x)
      out.at(x, y) = src.at(static_cast<int>(static_cast<long>(x) * src.width() / width), sy);
  }
  return out;
}

struct Fold {
  double x, y, radius, height_m;
};

}  // namespace

std::string data_dir() {
  const char* env = std::getenv("WEFT_DATA_DIR");
  const std::filesystem::path dir = env != nullptr && *env != '\0' ? env : WEFT_DEFAULT_DATA_DIR;
  return dir.lexically_normal().string();
}

DepthInput load_depth_input(const std::string& path, int width, int height, std::uint64_t seed) {
  require(width >= 0 && height >= 0 && (width == 0) == (height == 0), ErrorCode::invalid_argument,
          "frame size " + std::to_string(width) + "x" + std::to_string(height) + " (give both, both positive)");
  const std::string frame = path.empty() ? data_dir() + "/clopema/cloD01158.png" : path;
  DepthInput input;
  if (path == "synthetic" || (path.empty() && !std::filesystem::exists(frame))) {
    input.depth = synthetic_depth(width > 0 ? width : 640, height > 0 ? height : 480, seed);
    input.description = "generated frame (seed " + std::to_string(seed) + ")";
    return input;
  }
  input.depth = io::read_depth(frame);
  input.description = frame;
  if (width > 0 && (width != input.depth.width() || height != input.depth.height())) {
    input.depth = resample(input.depth, width, height);
    input.description += " resampled to " + std::to_string(width) + "x" + std::to_string(height);
  }
  return input;
}

Image<std::uint16_t> synthetic_depth(int width, int height, std::uint64_t seed) {
  require(width > 0 && height > 0, ErrorCode::invalid_argument, "generated frame needs a positive size");
  CaseRandom random(seed);
  std::vector<Fold> folds(12);
  for (Fold& f : folds)
    f = {random.uniform(0.3, 0.7) * width, random.uniform(0.3, 0.7) * height, random.uniform(0.04, 0.15) * width,
         random.uniform(0.01, 0.06)};
  Image<std::uint16_t> depth(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double lift_m = 0;
      for (const Fold& f : folds) {
        const double d2 = ((x - f.x) * (x - f.x) + (y - f.y) * (y - f.y)) / (f.radius * f.radius);
        lift_m = std::max(lift_m, f.height_m * std::exp(-d2));
      }
      const bool edge = lift_m > 0.004 && lift_m < 0.0045 && random.chance(0.5);
      depth.at(x, y) = edge ? 0 : static_cast<std::uint16_t>(std::lround(1000 * (1.1 - lift_m)));
    }
  }
  return depth;
}

Image<float> depth_metres(ConstImageView<std::uint16_t> depth, double depth_scale_m) {
  Image<float> metres(depth.width, depth.height);
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) metres.at(x, y) = static_cast<float>(depth.at(x, y) * depth_scale_m);
  }
  return metres;
}

Image<float> depth_heights(ConstImageView<std::uint16_t> depth) {
  std::uint16_t deepest = 0;
  for (int y = 0; y < depth.height; ++y)
    deepest = std::max(deepest, *std::max_element(depth.row(y), depth.row(y) + depth.width));
  Image<float> height(depth.width, depth.height);
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const std::uint16_t d = depth.at(x, y);
      height.at(x, y) = d == 0 ? std::numeric_limits<float>::quiet_NaN() : 0.001f * static_cast<float>(deepest - d);
    }
  }
  return height;
}

Image<float> noisy_depth_sequence(ConstImageView<std::uint16_t> depth, int frames, std::uint64_t seed) {
  const Image<float> metres = depth_metres(depth);
  Image<float> sequence(metres.width(), metres.height(), frames);
  CaseRandom random(seed);
  for (int i = 0; i < frames; ++i)
    for (int y = 0; y < metres.height(); ++y)
      for (int x = 0; x < metres.width(); ++x) {
        const float z = metres.at(x, y);
        sequence.at(x, y, i) = z > 0 ? z + static_cast<float>(random.uniform(-0.001, 0.001)) : 0.0f;
      }
  return sequence;
}

}  // namespace weft::harness
