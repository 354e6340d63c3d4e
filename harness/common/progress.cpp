// One self-overwriting stderr line per long run (progress.hpp).
#include "weft/harness/common/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace weft::harness {

Progress::Progress(std::string task, std::size_t total)
    : task_(std::move(task)),
      total_(total),
      visible_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (visible_) std::fprintf(stderr, "\r\033[K");
}

void Progress::update(std::size_t done, const std::string& what) {
  if (!visible_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string temporaries.
  std::string line = task_;
  line += " [";
  line += std::to_string(done);
  if (total_ > 0) {
    line += '/';
    line += std::to_string(total_);
  }
  line += "] ";
  line += what;
  line += " · ";
  line += format_duration(elapsed);
  if (total_ > 0 && done > 0) {
    line += ", about ";
    line += format_duration(elapsed / static_cast<double>(done) * static_cast<double>(total_ - done));
    line += " left";
  }
  // \033[K clears what a longer previous line left behind.
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  std::fflush(stderr);
}

std::string format_duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

}  // namespace weft::harness
