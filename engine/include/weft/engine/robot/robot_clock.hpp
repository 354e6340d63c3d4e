// Robot time: the simulated seconds that robot actions take (seed 002 §VII-B reports them), kept apart from
// the wall-clock time perception spends, so a run can report both without one polluting the other.
#pragma once

#include <string>
#include <vector>

namespace weft::engine {

struct ClockEntry {
  std::string action;  // what the robot did, e.g. "grasp_from_pile"
  double start_s = 0;  // robot time when it began
  double duration_s = 0;
};

// A clock that only moves when a robot action says so. Not thread-safe: one robot, one clock.
class SimulatedClock {
 public:
  double now_s() const { return now_s_; }
  // Advances by `duration_s` (finite, ≥ 0; throws weft::Error otherwise) and logs the action.
  void advance(double duration_s, const std::string& action);
  const std::vector<ClockEntry>& log() const { return log_; }

 private:
  double now_s_ = 0;
  std::vector<ClockEntry> log_;
};

}  // namespace weft::engine
