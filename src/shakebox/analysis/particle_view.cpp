// Particle views drawn to scale by gnuplot: 'with circles' takes the radius in x-axis units
// and 'set size ratio -1' makes one metre as long on both axes, so discs stay discs.
// io/figure.hpp offers no circle plot, so the script is written here and io::GnuplotScript draws it.
#include "shakebox/analysis/particle_view.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "shakebox/io/gnuplot_script.hpp"

namespace shakebox::analysis {

using io::gp_number;
using io::gp_quote;

void plot_particles(const ParticleView& view, const std::filesystem::path& png) {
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

  io::GnuplotScript gp;
  // One data file per panel with only the discs that reach into it: gnuplot's time goes
  // with the number of circles it clips, not with the pixels.
  std::vector<std::string> data(panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p) {
    std::vector<double> u, v, r, c;
    for (std::size_t i = 0; i < n; ++i) {
      if (view.u[i] + view.radius[i] < panels[p].first || view.u[i] - view.radius[i] > panels[p].second) continue;
      u.push_back(view.u[i]);
      v.push_back(view.v[i]);
      r.push_back(view.radius[i]);
      c.push_back(i < view.colour.size() ? view.colour[i] : 0.0);
    }
    data[p] = gp.columns({u, v, r, c});
  }
  double c_lo = view.colour_min, c_hi = view.colour_max;
  if (!(c_hi > c_lo) && !view.colour.empty()) {
    const auto [lo, hi] = std::minmax_element(view.colour.begin(), view.colour.end());
    c_lo = *lo;
    c_hi = *hi;
  }
  if (!(c_hi > c_lo)) c_hi = c_lo + (c_lo != 0.0 ? std::fabs(c_lo) : 1.0);  // gnuplot refuses an empty range
  std::string& script = gp.script;
  script += io::gp_viridis();
  script +=
      "set size ratio -1\nset tics out nomirror\nset cbrange [" + gp_number(c_lo) + ":" + gp_number(c_hi) + "]\n"
      // Fixed margins (in pixels, whatever the width) give every panel the same scale; one
      // colour bar at the right serves them all.
      "set lmargin at screen " + gp_number(110.0 / view.width_px) + "\nset rmargin at screen " +
      gp_number(1.0 - 200.0 / view.width_px) + "\nset colorbox user origin screen " + gp_number(1.0 - 170.0 / view.width_px) +
      ", screen 0.12 size screen " + gp_number(22.0 / view.width_px) + ", screen 0.76\n"
      "set cblabel " + gp_quote(view.colorbar_label) + "\nset xlabel " + gp_quote(view.xlabel) +
      "\nset ylabel " + gp_quote(view.ylabel) + "\nset yrange [" + gp_number(view.v_min) + ":" + gp_number(view.v_max) +
      "]\nset style fill solid 0.9 border lc rgb '#202020'\n";
  script += "set multiplot layout " + std::to_string(panels.size()) + ",1 title " + gp_quote(view.title) + "\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    script += "set xrange [" + gp_number(panels[p].first) + ":" + gp_number(panels[p].second) + "]\n";
    if (p > 0) script += "unset colorbox\n";
    script += n == 0 ? std::string("plot NaN notitle\n")
                     : "plot " + data[p] + " using 1:2:3:4 with circles lc palette lw 0.3 notitle\n";
  }
  script += "unset multiplot\n";

  gp.draw(png, view.width_px, height_px);
}

}  // namespace shakebox::analysis
