// Charts for the reports, drawn by gnuplot (Debian's gnuplot-nox) from data weft writes. The data and the
// script are kept beside the PNG (OUT.dat, OUT.gp), so anyone can redraw or restyle a chart by hand.
#pragma once

#include <string>

namespace weft::harness {

struct GnuplotChart {
  std::string png_path;  // where the chart goes; OUT.dat and OUT.gp are written beside it
  std::string data;      // the data file's text (whitespace-separated columns, quoted labels)
  // The plot commands. `$DATA` stands for the data file's path; the terminal and output are set already.
  std::string script;
  int width = 1200;  // pixels
  int height = 700;
};

// Writes the data and script, runs gnuplot and checks that the PNG appeared. weft::Error(backend_unavailable)
// when gnuplot is missing or fails, weft::Error(bad_file) when the files cannot be written.
void draw_chart(const GnuplotChart& chart);

}  // namespace weft::harness
