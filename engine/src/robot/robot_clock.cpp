// The simulated robot clock.
#include "weft/engine/robot/robot_clock.hpp"

#include <cmath>

#include "weft/core/error.hpp"

namespace weft::engine {

void SimulatedClock::advance(double duration_s, const std::string& action) {
  require(std::isfinite(duration_s) && duration_s >= 0, ErrorCode::invalid_argument,
          "robot clock: action '" + action + "' has a negative or non-finite duration");
  log_.push_back({action, now_s_, duration_s});
  now_s_ += duration_s;
}

}  // namespace weft::engine
