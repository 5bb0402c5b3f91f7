// Figures of several panels (ensemble maps in the layout of thesis fig. 3.27, the sweep's
// mosaic of fig. 3.30, comparisons of figs. 3.38-3.39, the long run's split map of fig.
// 3.45): a gnuplot script with its data files in a private temporary directory, drawn
// into a PNG that is written atomically. io/figure.hpp draws the single-panel figures
// with the quoting and palette declared here.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shakebox::io {

class GnuplotScript {
 public:
  GnuplotScript();
  ~GnuplotScript();
  GnuplotScript(const GnuplotScript&) = delete;
  GnuplotScript& operator=(const GnuplotScript&) = delete;

  // The script after `set terminal` and `set output`, which draw() adds.
  std::string script;

  // A data file for `binary matrix with image`: cell centres x, y and z[iy * nx + ix]
  // (NaN stays empty). Returns the file's name, quoted for the script.
  std::string matrix(const std::vector<double>& x, const std::vector<double>& y, const std::vector<float>& z);
    // "with image" for a regular grid (one seamless bitmap), "with image pixels" otherwise.
  [[nodiscard]] static std::string image_style(const std::vector<double>& x, const std::vector<double>& y);
  // A whitespace-separated table of equal-length columns (NaN becomes a gap).
  std::string columns(const std::vector<std::vector<double>>& cols);

  // pngcairo of width x height pixels; throws std::runtime_error naming the figure when
  // gnuplot is missing or fails.
  void draw(const std::filesystem::path& png, int width, int height) const;

 private:
  std::filesystem::path dir_;
  int files_ = 0;
};

// A single-quoted gnuplot string.
[[nodiscard]] std::string gp_quote(const std::string& s);
// A number for a script, %.10g.
[[nodiscard]] std::string gp_number(double v);
// The viridis palette the single-panel maps use.
[[nodiscard]] const char* gp_viridis();

}  // namespace shakebox::io
