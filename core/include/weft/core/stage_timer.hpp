// The wall time of one stage of work, measured from construction: kept in a list of milliseconds when the
// timer stops, and recorded as a trace event (weft/core/trace.hpp) when tracing is on. The robot loop times
// every perception stage with it, so its latency table and its Chrome trace come from the same clock.
#pragma once

#include <chrono>
#include <cstdint>
#include <string_view>
#include <vector>

#include "weft/core/trace.hpp"

namespace weft {

class StageTimer {
 public:
  // `name` and `category` must outlive the timer (string literals, as for trace::Scope). `into` may be null:
  // stop() then only returns the time.
  StageTimer(std::vector<double>* into, std::string_view name, std::string_view category = "stage") noexcept;
  ~StageTimer() { stop(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

  // Milliseconds since construction; the first call also appends them to `into` and ends the trace event.
  // Later calls return the same figure.
  double stop();

 private:
  std::vector<double>* into_;
  std::string_view name_;
  std::string_view category_;
  std::chrono::steady_clock::time_point start_;
  std::int64_t trace_begin_ns_;
  double ms_ = -1;
};

}  // namespace weft
