// gnuplot runs on a script file; its log is quoted when it fails.
#include "shakebox/io/gnuplot_script.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/figure.hpp"

namespace shakebox::io {

namespace fs = std::filesystem;

namespace {
std::string shell_word(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gp_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

const char* gp_viridis() {
  return "set palette defined (0 '#440154', 0.13 '#482878', 0.25 '#3e4989', 0.38 '#31688e', 0.5 '#26828e', "
         "0.63 '#1f9e89', 0.75 '#35b779', 0.88 '#6ece58', 1 '#fde725')\n";
}

GnuplotScript::GnuplotScript() {
  std::string pattern = (fs::temp_directory_path() / "shakebox-study-figure-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory for a figure");
  dir_ = pattern;
}

GnuplotScript::~GnuplotScript() {
  std::error_code ignored;
  fs::remove_all(dir_, ignored);
}

std::string GnuplotScript::matrix(const std::vector<double>& x_in, const std::vector<double>& y_in,
                                  const std::vector<float>& z_in) {
  // gnuplot cannot size the cells of a single row or column: such a map is drawn as two
  // equal rows (columns) a quarter of a unit either side.
  std::vector<double> x = x_in, y = y_in;
  std::vector<float> z = z_in;
  if (x.size() == 1) {
    x = {x_in[0] - 0.25, x_in[0] + 0.25};
    z.clear();
    for (float v : z_in) z.insert(z.end(), {v, v});
  }
  if (y.size() == 1) {
    y = {y_in[0] - 0.25, y_in[0] + 0.25};
    const std::vector<float> row = z;
    z.insert(z.end(), row.begin(), row.end());
  }
  const fs::path file = dir_ / ("matrix" + std::to_string(files_++) + ".bin");
  std::ofstream out(file, std::ios::binary);
  const auto put = [&](double v) {
    const float f = static_cast<float>(v);
    out.write(reinterpret_cast<const char*>(&f), sizeof f);
  };
  put(static_cast<double>(x.size()));
  for (double v : x) put(v);
  for (std::size_t iy = 0; iy < y.size(); ++iy) {
    put(y[iy]);
    for (std::size_t ix = 0; ix < x.size(); ++ix) {
      const std::size_t k = iy * x.size() + ix;
      put(k < z.size() ? static_cast<double>(z[k]) : NAN);
    }
  }
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return gp_quote(file.string());
}

std::string GnuplotScript::image_style(const std::vector<double>& x, const std::vector<double>& y) {
  const auto regular = [](const std::vector<double>& c) {
    for (std::size_t i = 2; i < c.size(); ++i) {
      if (std::fabs((c[i] - c[i - 1]) - (c[1] - c[0])) > 1e-3 * std::fabs(c[1] - c[0])) return false;
    }
    return true;
  };
  return regular(x) && regular(y) ? "with image" : "with image pixels";
}

std::string GnuplotScript::columns(const std::vector<std::vector<double>>& cols) {
  const fs::path file = dir_ / ("table" + std::to_string(files_++) + ".dat");
  std::ofstream out(file);
  std::size_t rows = 0;
  for (const auto& c : cols) rows = std::max(rows, c.size());
  for (std::size_t r = 0; r < rows; ++r) {
    bool gap = false;
    std::string line;
    for (const auto& c : cols) {
      const double v = r < c.size() ? c[r] : NAN;
      if (!std::isfinite(v)) gap = true;
      line += gp_number(v) + " ";
    }
    out << (gap ? std::string() : line) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return gp_quote(file.string());
}

void GnuplotScript::draw(const fs::path& png, int width, int height) const {
  if (!gnuplot_available()) {
    throw std::runtime_error("cannot draw " + png.string() +
                             ": gnuplot not found on PATH (install Debian's gnuplot-nox, or skip figures)");
  }
  write_atomic(png, [&](const fs::path& temporary) {
    const fs::path script_file = dir_ / "figure.gp", log_file = dir_ / "gnuplot.log";
    {
      std::ofstream out(script_file);
      out << "set encoding utf8\nset terminal pngcairo size " << width << "," << height
          << " noenhanced font 'DejaVu Sans,11' linewidth 1.2\nset output "
          << gp_quote(fs::absolute(temporary).string()) << "\n"
          << script << "\nunset output\n";
      if (!out) throw std::runtime_error("cannot write " + script_file.string());
    }
    const std::string command = "gnuplot " + shell_word(script_file.string()) + " > " + shell_word(log_file.string()) + " 2>&1";
    const int rc = std::system(command.c_str());
    std::error_code ec;
    const bool drawn = fs::exists(temporary, ec) && fs::file_size(temporary, ec) > 0;
    if (rc != 0 || !drawn) {
      std::string log;
      try {
        log = read_text(log_file);
      } catch (const std::exception&) {
      }
      if (log.size() > 600) log = log.substr(0, 600) + "...";
      throw std::runtime_error("gnuplot failed to draw " + png.string() + ": " + (log.empty() ? "no output" : log));
    }
  });
}

}  // namespace shakebox::io
