// The engine's view of an RGB-D camera: real hardware or hw_emul's renderer implement it.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"
#include "weft/engine/perception/depth_frame.hpp"

namespace weft::engine {

struct RgbdFrame {
  DepthFrame depth;
  Image<std::uint8_t> rgb;  // 3 planes R, G, B, registered to the depth image
};

class RgbdCamera {
 public:
  virtual ~RgbdCamera() = default;
  virtual CameraIntrinsics intrinsics() const = 0;
  // Takes one frame. Throws weft::Error when the camera cannot deliver one.
  virtual RgbdFrame capture() = 0;
};

}  // namespace weft::engine
