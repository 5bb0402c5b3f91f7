// PNG figures drawn by gnuplot (pngcairo): the data go to files in a private temporary
// directory, a script names axes, units, title and colour bar, and gnuplot renders into
// the temporary of io::write_atomic, so a figure appears complete or not at all.
#include "shakebox/io/figure.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/gnuplot_script.hpp"

namespace shakebox::io {
namespace {

std::optional<std::filesystem::path> find_gnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / "gnuplot";
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

// A POSIX shell single-quoted word.
std::string shell_word(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A directory of its own for one figure's data and script, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "shakebox-figure-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory for a figure");
    path_ = pattern;
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

std::string header(const std::string& title, const std::string& xlabel, const std::string& ylabel, int width,
                   int height) {
  std::string s = "set encoding utf8\n";
  s += "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
       " noenhanced font 'DejaVu Sans,12' linewidth 1.5\n";
  s += "set title " + gp_quote(title) + "\n";
  s += "set xlabel " + gp_quote(xlabel) + "\nset ylabel " + gp_quote(ylabel) + "\n";
  s += "set tics out nomirror\nset border 3\n";
  return s;
}

void run_gnuplot(const std::string& script, const ScratchDir& dir, const std::filesystem::path& png) {
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) {
    throw std::runtime_error("cannot draw " + png.string() +
                             ": gnuplot not found on PATH (install Debian's gnuplot-nox, or skip figures)");
  }
  write_atomic(png, [&](const std::filesystem::path& temporary) {
    const auto script_file = dir.path() / "figure.gp";
    const auto log_file = dir.path() / "gnuplot.log";
    {
      std::ofstream out(script_file);
      out << "set output " << gp_quote(std::filesystem::absolute(temporary).string()) << "\n" << script
          << "\nunset output\n";
      if (!out) throw std::runtime_error("cannot write " + script_file.string());
    }
    // The output is set after the terminal line inside the script; gnuplot allows either order.
    const std::string command = shell_word(gnuplot->string()) + " " + shell_word(script_file.string()) + " > " +
                                shell_word(log_file.string()) + " 2>&1";
    const int rc = std::system(command.c_str());
    std::error_code ec;
    const bool drawn = std::filesystem::exists(temporary, ec) && std::filesystem::file_size(temporary, ec) > 0;
    if (rc != 0 || !drawn) {
      std::string log;
      try { log = read_text(log_file); } catch (const std::exception&) {}
      if (log.size() > 600) log = log.substr(0, 600) + "...";
      throw std::runtime_error("gnuplot failed to draw " + png.string() + ": " + (log.empty() ? "no output" : log));
    }
  });
}

}  // namespace

bool gnuplot_available() { return find_gnuplot().has_value(); }

void plot_lines(const LinePlot& plot, const std::filesystem::path& png) {
  const ScratchDir dir;
  std::string script = header(plot.title, plot.xlabel, plot.ylabel, plot.width_px, plot.height_px);
  // Headroom above the data keeps the key clear of the curves.
  script += "set grid back lc rgb '#dddddd'\nset key top right opaque box\nset offsets 0, 0, graph 0.12, 0\n";
  if (plot.log_x) script += "set logscale x\nset format x '%.0e'\n";
  if (plot.log_y) script += "set logscale y\nset format y '%.0e'\n";
  std::string plots;
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    const auto file = dir.path() / ("series" + std::to_string(k) + ".dat");
    std::ofstream out(file);
    bool any = false;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      // A blank line breaks a line plot: non-finite points become gaps, never zeros.
      const bool valid = std::isfinite(s.x[i]) && std::isfinite(s.y[i]) &&
                         (!plot.log_x || s.x[i] > 0.0) && (!plot.log_y || s.y[i] > 0.0);
      if (valid) {
        out << gp_number(s.x[i]) << ' ' << gp_number(s.y[i]) << '\n';
        any = true;
      } else {
        out << '\n';
      }
    }
    if (!out) throw std::runtime_error("cannot write " + file.string());
    if (!any) continue;
    if (!plots.empty()) plots += ", \\\n  ";
    plots += gp_quote(file.string()) + " using 1:2 with " + s.style +
             (s.title.empty() ? std::string(" notitle") : " title " + gp_quote(s.title));
  }
  if (plots.empty()) {
    script += "set label 'no data' at graph 0.5, 0.5 center\nplot [0:1][0:1] NaN notitle\n";
  } else {
    script += "plot " + plots + "\n";
  }
  run_gnuplot(script, dir, png);
}

void plot_heatmap(const HeatMap& map, const std::filesystem::path& png) {
  const std::size_t nx = map.x.size(), ny = map.y.size();
  if (map.z.size() != nx * ny) throw std::invalid_argument("plot_heatmap: z must hold x.size() * y.size() values");
  const ScratchDir dir;
  std::string script = header(map.title, map.xlabel, map.ylabel, map.width_px, map.height_px);
  script += gp_viridis();
  script += "set cblabel " + gp_quote(map.colorbar_label) + "\nset colorbox\n";
  if (nx == 0 || ny == 0) {
    script += "set label 'no data' at graph 0.5, 0.5 center\nplot [0:1][0:1] NaN notitle\n";
    run_gnuplot(script, dir, png);
    return;
  }
  // Half a cell beyond the outer centres, so the first and last rows and columns show whole.
  const auto first_half = [](const std::vector<double>& c) { return c.size() > 1 ? 0.5 * (c[1] - c[0]) : 0.5; };
  const auto last_half = [](const std::vector<double>& c) {
    return c.size() > 1 ? 0.5 * (c[c.size() - 1] - c[c.size() - 2]) : 0.5;
  };
  script += "set xrange [" + gp_number(map.x.front() - first_half(map.x)) + ":" + gp_number(map.x.back() + last_half(map.x)) +
            "]\nset yrange [" + gp_number(map.y.front() - first_half(map.y)) + ":" +
            gp_number(map.y.back() + last_half(map.y)) + "]\n";
  // gnuplot's binary nonuniform matrix: N, x_0..x_N-1, then per row y, z_0..z_N-1 (float32).
  const auto file = dir.path() / "map.bin";
  {
    std::ofstream out(file, std::ios::binary);
    const auto put = [&](double v) {
      const float f = static_cast<float>(v);
      out.write(reinterpret_cast<const char*>(&f), sizeof f);
    };
    put(static_cast<double>(nx));
    for (double x : map.x) put(x);
    for (std::size_t iy = 0; iy < ny; ++iy) {
      put(map.y[iy]);
      for (std::size_t ix = 0; ix < nx; ++ix) put(map.z[iy * nx + ix]);
    }
    if (!out) throw std::runtime_error("cannot write " + file.string());
  }
  // 'with image' draws a regular grid as one bitmap, seamless; an irregular grid needs the
  // 'pixels' variant, one rectangle per cell. A NaN cell stays empty either way.
  const auto regular = [](const std::vector<double>& c) {
    for (std::size_t i = 2; i < c.size(); ++i) {
      if (std::fabs((c[i] - c[i - 1]) - (c[1] - c[0])) > 1e-3 * std::fabs(c[1] - c[0])) return false;
    }
    return true;
  };
  const bool pixels = !regular(map.x) || !regular(map.y);
  script += "plot " + gp_quote(file.string()) + " binary matrix with image" + (pixels ? " pixels" : "") + " notitle\n";
  run_gnuplot(script, dir, png);
}

}  // namespace shakebox::io
