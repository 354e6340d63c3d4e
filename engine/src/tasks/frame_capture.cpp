// Captures with retries after dropped frames (frame_capture.hpp).
#include "weft/engine/tasks/frame_capture.hpp"

#include "weft/core/error.hpp"

namespace weft::engine {

RgbdFrame capture_with_retries(RgbdCamera& camera, int max_retries,
                               const std::function<void(const std::string& why)>& dropped) {
  for (int attempt = 0;; ++attempt) {
    try {
      return camera.capture();
    } catch (const Error& e) {
      if (e.code() != ErrorCode::device_failure || attempt >= max_retries) throw;
      dropped(e.what());
    }
  }
}

}  // namespace weft::engine
