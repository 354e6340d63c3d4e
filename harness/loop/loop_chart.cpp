// The loop report's chart: gnuplot draws paper figure, weft goal and measured wall time per perception stage
// on a log axis. The data and the script are kept next to the PNG, so anyone can redraw it.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "weft/core/error.hpp"
#include "weft/harness/perception_loop.hpp"

namespace weft::harness {
namespace {

std::string value(const std::optional<double>& ms) { return ms ? std::to_string(*ms) : "NaN"; }

void write_data(const LoopReport& report, const std::filesystem::path& path) {
  std::ofstream data(path);
  data << "# stage paper_ms goal_ms measured_ms (NaN: none), scene " << report.scene << "\n";
  for (const auto& row : report.rows) {
    if (row.budget.kind != "perception") continue;
    data << '"' << row.budget.stage << "\" " << value(row.budget.paper_ms) << " " << value(row.budget.goal_ms) << " "
         << (row.implemented ? std::to_string(row.median_ms) : "NaN") << "\n";
  }
  require(data.good(), ErrorCode::bad_file, path.string() + ": cannot write the chart data");
}

void write_script(const std::filesystem::path& script, const std::filesystem::path& data,
                  const std::string& png_path, const std::string& scene) {
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 1200,650 noenhanced\n"
     << "set output '" << png_path << "'\n"
     << "set title 'weft loop, scene " << scene << ": latency per perception stage (a stage not implemented yet has no measured bar)'\n"
     << "set datafile missing 'NaN'\n"
     << "set logscale y\nset yrange [0.01:100000]\nset ylabel 'milliseconds (log scale)'\n"
     << "set style data histogram\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
     << "set boxwidth 0.9\nset xtics rotate by -30\nset grid ytics\nset key top left\n"
     << "plot '" << data.string() << "' using 2:xtic(1) title 'paper figure', '' using 3 title 'weft goal', "
     << "'' using 4 title 'measured (median)'\n";
  require(gp.good(), ErrorCode::bad_file, script.string() + ": cannot write the gnuplot script");
}

int run_gnuplot(const std::filesystem::path& script) {
  const pid_t pid = fork();
  require(pid >= 0, ErrorCode::backend_unavailable, "cannot fork gnuplot");
  if (pid == 0) {
    execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

void write_loop_chart(const LoopReport& report, const std::string& png_path) {
  std::filesystem::path stem(png_path);
  stem.replace_extension();
  const std::filesystem::path data = stem.string() + ".dat";
  const std::filesystem::path script = stem.string() + ".gp";
  write_data(report, data);
  write_script(script, data, png_path, report.scene);
  const int status = run_gnuplot(script);
  require(status != 127, ErrorCode::backend_unavailable, "gnuplot is not installed (apt-get install gnuplot-nox)");
  require(status == 0 && std::filesystem::exists(png_path), ErrorCode::backend_unavailable,
          "gnuplot failed on " + script.string());
}

}  // namespace weft::harness
