// PNG figures with axes, labels, titles and colour bars, drawn by gnuplot (Debian's
// gnuplot-nox, pngcairo terminal) from the same data the CSV files hold. Every figure
// is written atomically; a missing gnuplot is reported, never silently skipped.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shakebox::io {

struct Series {
  std::vector<double> x, y;
  std::string title;
  std::string style = "lines";  // gnuplot style: lines, points, linespoints, ...
};

struct LinePlot {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool log_x = false, log_y = false;
  int width_px = 1000, height_px = 650;
};

// z is row-major, z[iy * x.size() + ix]; x and y are the cell centres.
struct HeatMap {
  std::string title, xlabel, ylabel, colorbar_label;
  std::vector<double> x, y, z;
  int width_px = 1000, height_px = 750;
};

[[nodiscard]] bool gnuplot_available();
void plot_lines(const LinePlot& plot, const std::filesystem::path& png);
void plot_heatmap(const HeatMap& map, const std::filesystem::path& png);

}  // namespace shakebox::io
