// Progress of long runs (benchmark sweeps, callgrind runs, profiling loops) on stderr: what is running, how
// far it got and the time left. Silent when stderr is not a terminal, so logs and pipes stay clean.
#pragma once

#include <chrono>
#include <string>

namespace weft::harness {

class Progress {
 public:
  // `total` steps of `task`; 0 when the total is unknown (then no time left is shown).
  Progress(std::string task, std::size_t total);
  ~Progress();  // clears the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Step `done` of the total is starting, described by `what`.
  void update(std::size_t done, const std::string& what);
  bool visible() const { return visible_; }

 private:
  std::string task_;
  std::size_t total_;
  bool visible_;
  std::chrono::steady_clock::time_point start_;
};

// "42 s", "3 min 5 s", "1 h 2 min".
std::string format_duration(double seconds);

}  // namespace weft::harness
