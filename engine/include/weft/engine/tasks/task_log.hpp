// What a task loop reports besides its motions: the events it logged on the robot clock and each stage's
// verdict by the engine's own checks. Every loop of tasks/ reports in these terms, so the trials tally them alike.
#pragma once

#include <string>

namespace weft::engine {

struct RobotLoopEvent {
  double robot_time_s = 0;
  std::string what;
};

// One stage's verdict by the engine's own checks. A step of the paper the loop does not carry out fails its stage.
struct StageVerdict {
  std::string stage;
  bool passed = false;
  std::string reason;  // why it failed; empty when it passed
};

}  // namespace weft::engine
