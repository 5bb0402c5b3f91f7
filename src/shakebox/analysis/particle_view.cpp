// Particle views drawn to scale by gnuplot: 'with circles' takes the radius in x-axis units
// and 'set size ratio -1' makes one metre as long on both axes, so discs stay discs.
// io/figure.hpp offers no circle plot yet, hence the small gnuplot driver of its own here.
#include "shakebox/analysis/particle_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/figure.hpp"

namespace shakebox::analysis {
namespace {

std::string gp_string(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string shell_word(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

void plot_particles(const ParticleView& view, const std::filesystem::path& png) {
  if (!io::gnuplot_available()) {
    throw std::runtime_error("cannot draw " + png.string() +
                             ": gnuplot not found on PATH (install Debian's gnuplot-nox, or skip figures)");
  }
  const std::size_t n = std::min({view.u.size(), view.v.size(), view.radius.size()});
  auto panels = view.panels;
  if (panels.empty()) {
    double lo = 0.0, hi = 1.0;
    if (n > 0) {
      lo = *std::min_element(view.u.begin(), view.u.begin() + static_cast<long>(n));
      hi = *std::max_element(view.u.begin(), view.u.begin() + static_cast<long>(n));
    }
    panels.emplace_back(lo, hi > lo ? hi : lo + 1.0);
  }
  const double v_span = view.v_max > view.v_min ? view.v_max - view.v_min : 1.0;
  // Height from the aspect of the widest panel plus room for labels, title and colour bar.
  double u_span = 0.0;
  for (const auto& [a, b] : panels) u_span = std::max(u_span, b - a);
  const double plot_px = view.width_px - 310.0;
  const int panel_px = static_cast<int>(std::ceil(plot_px * v_span / u_span)) + 110;
  const int height_px = static_cast<int>(panels.size()) * panel_px + 60;

  char dir_pattern[] = "/tmp/shakebox-view-XXXXXX";
  if (::mkdtemp(dir_pattern) == nullptr) throw std::runtime_error("cannot create a temporary directory for a figure");
  const std::filesystem::path dir = dir_pattern;
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() { std::error_code ignored; std::filesystem::remove_all(dir, ignored); }
  } cleanup{dir};

  // One data file per panel with only the discs that reach into it: gnuplot's time goes
  // with the number of circles it clips, not with the pixels.
  std::vector<std::filesystem::path> data(panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p) {
    data[p] = dir / ("panel" + std::to_string(p) + ".dat");
    std::ofstream out(data[p]);
    for (std::size_t i = 0; i < n; ++i) {
      if (view.u[i] + view.radius[i] < panels[p].first || view.u[i] - view.radius[i] > panels[p].second) continue;
      const double c = i < view.colour.size() ? view.colour[i] : 0.0;
      out << number(view.u[i]) << ' ' << number(view.v[i]) << ' ' << number(view.radius[i]) << ' ' << number(c) << '\n';
    }
    if (!out) throw std::runtime_error("cannot write " + data[p].string());
  }
  double c_lo = view.colour_min, c_hi = view.colour_max;
  if (!(c_hi > c_lo) && !view.colour.empty()) {
    const auto [lo, hi] = std::minmax_element(view.colour.begin(), view.colour.end());
    c_lo = *lo;
    c_hi = *hi;
  }
  if (!(c_hi > c_lo)) c_hi = c_lo + (c_lo != 0.0 ? std::fabs(c_lo) : 1.0);  // gnuplot refuses an empty range
  const std::string terminal = "set encoding utf8\nset terminal pngcairo size " + std::to_string(view.width_px) +
                               "," + std::to_string(height_px) + " noenhanced font 'DejaVu Sans,12'\n";
  std::string script =
      "set palette defined (0 '#440154', 0.25 '#3e4989', 0.5 '#26828e', 0.75 '#35b779', 1 '#fde725')\n"
      "set size ratio -1\nset tics out nomirror\nset cbrange [" + number(c_lo) + ":" + number(c_hi) + "]\n"
      // Fixed margins (in pixels, whatever the width) give every panel the same scale; one
      // colour bar at the right serves them all.
      "set lmargin at screen " + number(110.0 / view.width_px) + "\nset rmargin at screen " +
      number(1.0 - 200.0 / view.width_px) + "\nset colorbox user origin screen " + number(1.0 - 170.0 / view.width_px) +
      ", screen 0.12 size screen " + number(22.0 / view.width_px) + ", screen 0.76\n"
      "set cblabel " + gp_string(view.colorbar_label) + "\nset xlabel " + gp_string(view.xlabel) +
      "\nset ylabel " + gp_string(view.ylabel) + "\nset yrange [" + number(view.v_min) + ":" + number(view.v_max) +
      "]\nset style fill solid 0.9 border lc rgb '#202020'\n";
  script += "set multiplot layout " + std::to_string(panels.size()) + ",1 title " + gp_string(view.title) + "\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    script += "set xrange [" + number(panels[p].first) + ":" + number(panels[p].second) + "]\n";
    if (p > 0) script += "unset colorbox\n";
    script += n == 0 ? std::string("plot NaN notitle\n")
                     : "plot " + gp_string(data[p].string()) + " using 1:2:3:4 with circles lc palette lw 0.3 notitle\n";
  }
  script += "unset multiplot\n";

  io::write_atomic(png, [&](const std::filesystem::path& temporary) {
    const auto script_file = dir / "view.gp";
    const auto log_file = dir / "gnuplot.log";
    {
      std::ofstream out(script_file);
      out << terminal << "set output " << gp_string(std::filesystem::absolute(temporary).string()) << "\n"
          << script << "unset output\n";
      if (!out) throw std::runtime_error("cannot write " + script_file.string());
    }
    const std::string command = "gnuplot " + shell_word(script_file.string()) + " > " + shell_word(log_file.string()) + " 2>&1";
    const int rc = std::system(command.c_str());
    std::error_code ec;
    if (rc != 0 || !std::filesystem::exists(temporary, ec) || std::filesystem::file_size(temporary, ec) == 0) {
      std::string log;
      try { log = io::read_text(log_file); } catch (const std::exception&) {}
      if (log.size() > 600) log = log.substr(0, 600) + "...";
      throw std::runtime_error("gnuplot failed to draw " + png.string() + ": " + (log.empty() ? "no output" : log));
    }
  });
}

}  // namespace shakebox::analysis
