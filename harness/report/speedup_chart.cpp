// The speed-up chart of a benchmark run: per fast benchmark, × the reference and × the fastest peer measured
// in the same run (bench_results.hpp). The fastest peer is the honest comparison where there are several.
#include <algorithm>
#include <sstream>

#include "weft/core/error.hpp"
#include "weft/harness/bench/bench_results.hpp"
#include "weft/harness/report/gnuplot.hpp"

namespace weft::harness {
namespace {

// A benchmark's label without the trailing "/real_time" that Google Benchmark appends.
std::string label(const Speedup& s) {
  const std::string suffix = "/real_time";
  std::string name = s.name;
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    name.resize(name.size() - suffix.size());
  }
  return name;
}

std::string chart_data(const std::vector<Speedup>& rows) {
  std::ostringstream data;
  data << "# benchmark x_reference x_fastest_peer fastest_peer (NaN: not measured in this run)\n";
  for (const auto& s : rows) {
    const auto fastest = std::min_element(s.over_peers.begin(), s.over_peers.end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
    data << '"' << label(s) << "\" " << (s.over_reference ? std::to_string(*s.over_reference) : "NaN") << " "
         << (fastest != s.over_peers.end() ? std::to_string(fastest->second) + " " + fastest->first : "NaN -") << "\n";
  }
  return data.str();
}

}  // namespace

void write_speedup_chart(const std::vector<Speedup>& speedups, const std::string& png_path) {
  const bool any_ratio = std::any_of(speedups.begin(), speedups.end(),
                                     [](const Speedup& s) { return s.over_reference || !s.over_peers.empty(); });
  require(any_ratio, ErrorCode::invalid_argument,
          "no speed-up to chart: the run has no fast backend measured beside its reference or a peer");
  const std::string script =
      "set title 'Speed-up of each fast backend (median real time; 1 = as fast; above 1 = faster)'\n"
      "set datafile missing 'NaN'\n"
      "set logscale y\nset ylabel 'speed-up (log scale)'\n"
      "set style data histogram\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
      "set boxwidth 0.9\nset xtics rotate by -60 font ',8'\nset grid ytics\nset key top left\n"
      "set bmargin 18\nset rmargin 16\n"
      "plot $DATA using 2:xtic(1) title 'x reference', '' using 3 title 'x fastest peer (same run)', "
      "1 with lines lc 'black' dt 2 notitle\n";
  const int width = std::max(1200, 24 * static_cast<int>(speedups.size()));
  draw_chart({png_path, chart_data(speedups), script, width, 800});
}

}  // namespace weft::harness
