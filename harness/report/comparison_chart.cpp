// The chart of a regression run (`weft compare --chart`): every matched benchmark's change of median, red when
// it is a significant slowdown beyond the threshold, green for a significant speed-up, grey otherwise.
#include <algorithm>
#include <sstream>

#include "weft/core/error.hpp"
#include "weft/harness/bench/compare.hpp"
#include "weft/harness/report/gnuplot.hpp"

namespace weft::harness {
namespace {

// gnuplot's `lc rgb variable` reads a colour as a 24-bit integer.
int colour(Verdict verdict) {
  switch (verdict) {
    case Verdict::slower: return 0xd62728;
    case Verdict::faster: return 0x2ca02c;
    case Verdict::unchanged:
    case Verdict::too_few_repetitions: return 0x999999;
  }
  return 0x999999;
}

std::string chart_data(const Comparison& comparison) {
  std::ostringstream data;
  data << "# index change_percent colour verdict benchmark\n";
  int index = 0;
  for (const auto& change : comparison.changes) {
    data << index++ << " " << 100.0 * change.change << " " << colour(change.verdict) << " " << to_string(change.verdict)
         << " \"" << change.name << "\"\n";
  }
  return data.str();
}

}  // namespace

void write_comparison_chart(const Comparison& comparison, const CompareOptions& options, const std::string& png_path) {
  require(!comparison.changes.empty(), ErrorCode::invalid_argument,
          "no benchmark is in both runs, so there is no change to chart");
  const std::string threshold = std::to_string(100.0 * options.threshold);
  const std::string script =
      "set title 'Change of each median, new run against base (red: significant slowdown beyond " + threshold +
      "%; green: significant speed-up)'\n"
      "set ylabel 'change of median (%; above 0 = slower)'\n"
      "set style fill solid 0.8 border -1\nset boxwidth 0.8\nset grid ytics\nset key off\n"
      "set xtics rotate by -60 font ',8'\nset bmargin 18\nset rmargin 16\n"
      "plot $DATA using 1:2:3:xtic(5) with boxes lc rgb variable, " +
      threshold + " with lines lc 'black' dt 2, -" + threshold + " with lines lc 'black' dt 2\n";
  const int width = std::max(1200, 24 * static_cast<int>(comparison.changes.size()));
  draw_chart({png_path, chart_data(comparison), script, width, 800});
}

}  // namespace weft::harness
