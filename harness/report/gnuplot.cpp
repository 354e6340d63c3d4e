// Runs gnuplot on a script written beside the chart (gnuplot.hpp).
#include "weft/harness/report/gnuplot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "weft/core/error.hpp"

namespace weft::harness {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
  require(file.good(), ErrorCode::bad_file, path.string() + ": cannot write chart file");
}

std::string substitute_data_path(std::string script, const std::string& data_path) {
  const std::string token = "$DATA";
  for (auto at = script.find(token); at != std::string::npos; at = script.find(token, at + data_path.size())) {
    script.replace(at, token.size(), "'" + data_path + "'");
  }
  return script;
}

// fork + exec rather than system(): no shell, so paths need no quoting and the exit status is gnuplot's own.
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

void draw_chart(const GnuplotChart& chart) {
  std::filesystem::path stem(chart.png_path);
  stem.replace_extension();
  const std::filesystem::path data = stem.string() + ".dat";
  const std::filesystem::path script = stem.string() + ".gp";
  write_text(data, chart.data);
  write_text(script, "set terminal pngcairo size " + std::to_string(chart.width) + "," + std::to_string(chart.height) +
                         " noenhanced\nset output '" + chart.png_path + "'\n" +
                         substitute_data_path(chart.script, data.string()));
  std::filesystem::remove(chart.png_path);
  const int status = run_gnuplot(script);
  require(status != 127, ErrorCode::backend_unavailable, "gnuplot is not installed (apt-get install gnuplot-nox)");
  require(status == 0 && std::filesystem::exists(chart.png_path), ErrorCode::backend_unavailable,
          "gnuplot failed on " + script.string());
}

}  // namespace weft::harness
