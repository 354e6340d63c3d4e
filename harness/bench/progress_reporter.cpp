// The console reporter with a progress line (progress_reporter.hpp).
#include "progress_reporter.hpp"

#include <unistd.h>

#include <cstdio>

namespace weft::harness {
namespace {

benchmark::ConsoleReporter::OutputOptions console_options() {
  return isatty(STDOUT_FILENO) == 1 ? benchmark::ConsoleReporter::OO_ColorTabular
                                    : benchmark::ConsoleReporter::OO_Tabular;
}

}  // namespace

ProgressReporter::ProgressReporter(std::size_t runs)
    : benchmark::ConsoleReporter(console_options()), progress_("weft bench", runs) {}

void ProgressReporter::ReportRuns(const std::vector<Run>& report) {
  // Clear the progress line before the table's next row, then draw it again below.
  if (progress_.visible()) std::fprintf(stderr, "\r\033[K");
  benchmark::ConsoleReporter::ReportRuns(report);
  GetOutputStream().flush();
  for (const Run& run : report) {
    if (run.run_type == Run::RT_Iteration) ++done_;
  }
  if (!report.empty()) progress_.update(done_, report.back().benchmark_name());
}

}  // namespace weft::harness
