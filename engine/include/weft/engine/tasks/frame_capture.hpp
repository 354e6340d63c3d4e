// A task loop's capture: a frame the camera dropped (device_failure) is captured again, at most
// `max_retries` times, each drop told to `dropped` so that the loop logs it.
#pragma once

#include <functional>
#include <string>

#include "weft/engine/robot/rgbd_camera.hpp"

namespace weft::engine {

RgbdFrame capture_with_retries(RgbdCamera& camera, int max_retries,
                               const std::function<void(const std::string& why)>& dropped);

}  // namespace weft::engine
