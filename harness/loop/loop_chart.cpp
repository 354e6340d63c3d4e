// The loop report's chart: paper figure, weft goal and measured wall time per perception stage, log axis.
#include <sstream>

#include "weft/harness/loop/perception_loop.hpp"
#include "weft/harness/report/gnuplot.hpp"

namespace weft::harness {
namespace {

std::string value(const std::optional<double>& ms) { return ms ? std::to_string(*ms) : "NaN"; }

std::string chart_data(const LoopReport& report) {
  std::ostringstream data;
  data << "# stage paper_ms goal_ms measured_ms (NaN: none), scene " << report.scene << "\n";
  for (const auto& row : report.rows) {
    if (row.budget.kind != "perception") continue;
    data << '"' << row.budget.stage << "\" " << value(row.budget.paper_ms) << " " << value(row.budget.goal_ms) << " "
         << (row.implemented ? std::to_string(row.median_ms) : "NaN") << "\n";
  }
  return data.str();
}

}  // namespace

void write_loop_chart(const LoopReport& report, const std::string& png_path) {
  const std::string script =
      "set title 'weft loop, scene " + report.scene +
      ": latency per perception stage (a stage not implemented yet has no measured bar)'\n"
      "set datafile missing 'NaN'\n"
      "set logscale y\nset yrange [0.01:100000]\nset ylabel 'milliseconds (log scale)'\n"
      "set style data histogram\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
      "set boxwidth 0.9\nset xtics rotate by -30\nset grid ytics\nset key top left\n"
      "plot $DATA using 2:xtic(1) title 'paper figure', '' using 3 title 'weft goal', "
      "'' using 4 title 'measured (median)'\n";
  draw_chart({png_path, chart_data(report), script});
}

}  // namespace weft::harness
