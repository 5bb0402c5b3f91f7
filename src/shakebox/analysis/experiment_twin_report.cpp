// The twin's comparison written out: the observations of thesis 2.2.6 beside the twin's
// measured values (report.md, experiment.json), the data behind them (stripes.csv,
// density_map.csv) and the figures in the thesis' layouts (figs. 2.12, 2.15, 2.16).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "shakebox/analysis/experiment_twin.hpp"
#include "shakebox/analysis/render.hpp"
#include "shakebox/analysis/stripe_tracking.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/csv.hpp"
#include "shakebox/io/figure.hpp"
#include "shakebox/io/gnuplot_script.hpp"
#include "shakebox/io/image.hpp"
#include "shakebox/io/number_text.hpp"

namespace shakebox::analysis {
namespace {
namespace fs = std::filesystem;

// Fig. 2.16 as read in the thesis' text: stripes at about these times since the recording start.
struct ObservedCount {
  double time;  // [s]
  int stripes;
};
constexpr std::array<ObservedCount, 4> kObservedCounts{{{10.0, 12}, {100.0, 9}, {1400.0, 5}, {3400.0, 4}}};
constexpr double kEndZone = 0.1;          // [m] "between x = 0.0 and 0.1 m and between 0.4 and 0.5 m"
constexpr double kDriftUntil = 200.0;     // [s] "during the first 200 seconds all stripes move about 5 cm"
constexpr double kObservedDrift = 0.05;   // [m]
constexpr double kStripesFormed = 10.0;   // [s] distinct stripes (fig. 2.11)

std::string num(double v, const char* f = "%.3g") { return std::isfinite(v) ? io::number_text(v, f) : "-"; }

// Median of the counts of frames within max(2 s, 5 %) of t; none if no frame is that close.
template <class Count>
std::optional<double> count_near(const std::vector<TwinFrame>& frames, double t, Count count) {
  const double window = std::max(2.0, 0.05 * t);
  std::vector<double> v;
  for (const TwinFrame& f : frames) {
    const int c = count(f);
    if (c >= 0 && std::fabs(f.time - t) <= window) v.push_back(c);
  }
  if (v.empty()) return std::nullopt;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  double m = v[v.size() / 2];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2)));
  return m;
}

// The stripes' common drift: the mean shift of stripes matched one to one between
// successive frames, summed; drift[k] at frames[k].time.
std::vector<double> cumulative_drift(const std::vector<TwinFrame>& frames, double length) {
  std::vector<double> drift(frames.size(), 0.0);
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const auto& a = frames[k - 1].stripes;
    const auto& b = frames[k].stripes;
    double sum = 0.0;
    int matched = 0;
    for (const Stripe& s : b) {
      const Stripe* only = nullptr;
      int overlaps = 0;
      for (const Stripe& p : a) {
        if (stripes_overlap(p, s, length)) {
          only = &p;
          ++overlaps;
        }
      }
      if (overlaps != 1) continue;
      int back = 0;  // the earlier stripe overlaps only this one too
      for (const Stripe& q : b) back += stripes_overlap(*only, q, length) ? 1 : 0;
      if (back != 1) continue;
      sum += s.center - only->center;
      ++matched;
    }
    drift[k] = drift[k - 1] + (matched > 0 ? sum / matched : 0.0);
  }
  return drift;
}

double drift_at(const std::vector<TwinFrame>& frames, const std::vector<double>& drift, double t) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (std::fabs(frames[k].time - t) < std::fabs(frames[best].time - t)) best = k;
  }
  return drift[best];
}

// Frames stacked top to bottom as the camera saw them, dark seeds on a bright tray (the
// thesis' inverted colours), each titled with its time since the recording start, on the
// tray's axes in metres. Without gnuplot the bare frames, 6 px apart.
void write_montage(const std::vector<const core::Snapshot*>& frames, const std::string& title, const fs::path& png) {
  RenderOptions o;
  o.particle = 0.0f;
  o.tray = 1.0f;
  std::vector<io::GreyImage> images;
  for (const core::Snapshot* s : frames) images.push_back(render_top_down(*s, o));
  if (images.empty()) return;
  if (!io::gnuplot_available()) {
    constexpr int kGap = 6;
    int height = 0;
    for (const auto& i : images) height += i.height + kGap;
    io::GreyImage out(images.front().width, height - kGap, 0.5f);
    int y0 = 0;
    for (const auto& i : images) {
      for (int y = 0; y < i.height; ++y) {
        for (int x = 0; x < std::min(i.width, out.width); ++x) out.at(x, y0 + y) = i.at(x, y);
      }
      y0 += i.height + kGap;
    }
    io::write_grey_png(png, out);
    return;
  }
  io::GnuplotScript gp;
  std::string& script = gp.script;
  const double lx = frames.front()->box.length[0], ly = frames.front()->box.length[1];
  const int width_px = 1400, panel_px = static_cast<int>(std::lround(1150.0 * ly / lx)) + 110;
  script += "set palette grey\nunset colorbox\nset size ratio -1\nset tics out nomirror\n"
            "set xrange [0:" + io::gp_number(lx) + "]\nset yrange [0:" + io::gp_number(ly) + "]\n"
            "set lmargin at screen " + io::gp_number(110.0 / width_px) + "\nset rmargin at screen " +
            io::gp_number(1.0 - 40.0 / width_px) + "\nset cbrange [0:1]\nset ylabel 'y [m]'\n"
            // The same margins in every panel, the last one's x label included, so every
            // frame is drawn at one scale.
            "set tmargin 2.5\nset bmargin 3.5\n";
  script += "set multiplot layout " + std::to_string(frames.size()) + ",1 title " + io::gp_quote(title) + "\n";
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const io::GreyImage& image = images[k];
    // Row 0 of a rendered frame is the tray's far side, y = ly.
    std::vector<double> x(static_cast<std::size_t>(image.width)), y(static_cast<std::size_t>(image.height));
    for (int i = 0; i < image.width; ++i) x[static_cast<std::size_t>(i)] = (i + 0.5) * lx / image.width;
    std::vector<float> z(image.value.size());
    for (int j = 0; j < image.height; ++j) {
      y[static_cast<std::size_t>(j)] = (j + 0.5) * ly / image.height;
      for (int i = 0; i < image.width; ++i) {
        z[static_cast<std::size_t>(j) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(i)] =
            image.at(i, image.height - 1 - j);
      }
    }
    script += "set title " + io::gp_quote("t = " + num(frames[k]->time, "%.2f") + " s") + "\n";
    script += k + 1 == frames.size() ? "set xlabel 'x in the tray [m]'\n" : "unset xlabel\n";
    script += "plot " + gp.matrix(x, y, z) + " binary matrix " + io::GnuplotScript::image_style(x, y) + " notitle\n";
  }
  script += "unset multiplot\n";
  gp.draw(png, width_px, panel_px * static_cast<int>(frames.size()) + 40);
}

void write_figures(const TwinResults& r, const fs::path& out, io::Json& j) {
  io::Json warnings = io::Json::array();
  std::vector<const core::Snapshot*> first;
  std::string first_times;
  for (const auto& p : r.pictures) {
    if (p.size() == 0 || (!first.empty() && p.time == first.back()->time)) continue;
    first.push_back(&p);
    if (!first_times.empty()) first_times += ", ";
    first_times += num(p.time, "%.2f");
  }
  write_montage(first, "The twin's first seconds as the camera saw them (cf. thesis fig. 2.12)",
                out / "frames_first_5s.png");
  write_montage({&r.pictures.front(), &r.last}, "The twin at the recording start and at its end (cf. thesis fig. 2.15)",
                out / "frames_start_end.png");
  j["figures"]["frames_first_5s"] = "frames_first_5s.png (t = " + first_times + " s)";
  j["figures"]["frames_start_end"] = "frames_start_end.png (t = " + num(r.pictures.front().time, "%.2f") + " and " +
                                     num(r.last.time, "%.1f") + " s)";
  if (!io::gnuplot_available()) {
    warnings.push_back("figures with axes not drawn: gnuplot not found on PATH (install Debian's gnuplot-nox)");
    j["warnings"] = warnings;
    return;
  }
  io::LinePlot counts;
  counts.title = "Stripes against time: the twin and the experiment (thesis fig. 2.16)";
  counts.xlabel = "t since the recording start [s]";
  counts.ylabel = "stripes";
  counts.log_x = true;
  io::Series density{{}, {}, "twin, density profile", "lines lw 1"}, camera{{}, {}, "twin, camera frames", "points pt 7 ps 0.4"};
  for (const TwinFrame& f : r.frames) {
    if (f.time <= 0.0) continue;
    density.x.push_back(f.time);
    density.y.push_back(static_cast<double>(f.stripes.size()));
    if (f.camera_stripes >= 0) {
      camera.x.push_back(f.time);
      camera.y.push_back(f.camera_stripes);
    }
  }
  io::Series observed{{}, {}, "experiment (2.2.6)", "points pt 5 ps 2"};
  for (const auto& o : kObservedCounts) {
    observed.x.push_back(o.time);
    observed.y.push_back(o.stripes);
  }
  counts.series = {density, camera, observed};
  io::plot_lines(counts, out / "stripes_vs_time.png");
  j["figures"]["stripes_vs_time"] = "stripes_vs_time.png";

  // Fig. 2.16: the density evolution in three pieces of equal length.
  const double end = r.map_times.empty() ? 0.0 : r.map_times.back();
  io::Json pieces = io::Json::array();
  for (int piece = 0; piece < 3; ++piece) {
    const double t0 = end * piece / 3.0, t1 = end * (piece + 1) / 3.0;
    io::HeatMap map;
    map.title = "Density n(x)/N, the twin, t = " + num(t0, "%.0f") + " to " + num(t1, "%.0f") + " s (cf. thesis fig. 2.16)";
    map.xlabel = "x in the tray [m]";
    map.ylabel = "t since the recording start [s]";
    map.colorbar_label = "n(x)/N per " + num(r.options.map_cell_width * 1e3, "%g") + " mm";
    for (std::size_t c = 0; c < r.map_cells; ++c) map.x.push_back((c + 0.5) * r.length / static_cast<double>(r.map_cells));
    for (std::size_t k = 0; k < r.map_times.size(); ++k) {
      const double t = r.map_times[k];
      if (t < t0 || (t >= t1 && piece < 2) || t > t1) continue;
      map.y.push_back(t);
      for (std::size_t c = 0; c < r.map_cells; ++c) map.z.push_back(r.map[k * r.map_cells + c]);
    }
    if (map.y.size() < 2) continue;
    const std::string name = "density_evolution_" + std::to_string(piece + 1) + ".png";
    io::plot_heatmap(map, out / name);
    pieces.push_back(name);
  }
  j["figures"]["density_evolution"] = pieces;
  j["warnings"] = warnings;
}

}  // namespace

io::Json write_twin_comparison(const TwinResults& r, const fs::path& out) {
  fs::create_directories(out);
  io::Json j = io::Json::object();
  j["run"] = r.options.run_dir.string();
  j["source"] = r.source;
  j["particles"] = static_cast<double>(r.particles);
  j["recording_start_s"] = r.recording_start;
  j["frames"] = static_cast<double>(r.frames.size());
  const double last = r.frames.back().time;
  j["recorded_s"] = last;
  j["options"]["stripe_factor"] = r.options.stripe_factor;
  j["options"]["stripe_min_width_m"] = r.options.stripe_min_width;
  j["options"]["cell_width_m"] = r.options.cell_width;
  j["options"]["camera_every"] = r.options.camera_every;
  j["options"]["static_share_of_radius"] = r.options.static_share_of_radius;

  // Counts at the thesis' times.
  io::Json counts = io::Json::array();
  std::string count_rows;
  for (const auto& o : kObservedCounts) {
    const auto d = count_near(r.frames, o.time, [](const TwinFrame& f) { return static_cast<int>(f.stripes.size()); });
    const auto c = count_near(r.frames, o.time, [](const TwinFrame& f) { return f.camera_stripes; });
    io::Json e = io::Json::object();
    e["time_s"] = o.time;
    e["experiment"] = o.stripes;
    e["twin_density"] = d ? io::Json(*d) : io::Json();
    e["twin_camera"] = c ? io::Json(*c) : io::Json();
    counts.push_back(e);
    count_rows += "| stripes at " + num(o.time, "%g") + " s | " + std::to_string(o.stripes) + " | " +
                  (d ? num(*d, "%g") : std::string("not reached")) + " | " + (c ? num(*c, "%g") : std::string("-")) + " |\n";
  }
  j["stripe_counts"] = counts;

  // Where stripes live, once formed.
  double ends = 0.0, middle = 0.0, frames_formed = 0.0;
  for (const TwinFrame& f : r.frames) {
    if (f.time < kStripesFormed) continue;
    ++frames_formed;
    for (const Stripe& s : f.stripes) (s.center < kEndZone || s.center >= r.length - kEndZone ? ends : middle) += 1.0;
  }
  const double end_share = ends + middle > 0.0 ? ends / (ends + middle) : NAN;
  const double end_length_share = 2.0 * kEndZone / r.length;
  j["end_zones"]["stripes_per_frame_in_end_zones"] = frames_formed > 0 ? ends / frames_formed : NAN;
  j["end_zones"]["stripes_per_frame_in_middle"] = frames_formed > 0 ? middle / frames_formed : NAN;
  j["end_zones"]["share_of_stripes_in_end_zones"] = end_share;
  j["end_zones"]["share_of_length"] = end_length_share;

  // The stripes' common drift.
  const auto drift = cumulative_drift(r.frames, r.length);
  const double d_formed = drift_at(r.frames, drift, kStripesFormed);
  const double d_200 = drift_at(r.frames, drift, std::min(kDriftUntil, last));
  const double d_end = drift.back();
  // No stripe to follow is no drift measured, not a drift of zero.
  const auto sighted = [&](double t0, double t1) {
    return std::any_of(r.frames.begin(), r.frames.end(),
                       [&](const TwinFrame& f) { return f.time >= t0 && f.time <= t1 && !f.stripes.empty(); });
  };
  const double early = sighted(kStripesFormed, kDriftUntil) ? d_200 - d_formed : NAN;
  const double later = last > kDriftUntil && sighted(kDriftUntil, last) ? d_end - d_200 : NAN;
  j["drift"]["from_10_to_200_s_m"] = last >= kDriftUntil ? early : NAN;
  j["drift"]["after_200_s_m"] = later;
  j["drift"]["until_s"] = std::min(kDriftUntil, last);
  j["drift"]["to_then_m"] = early;

  // Who keeps their place on the floor from one period to the next.
  double in = 0, in_static = 0, outside = 0, outside_static = 0;
  double jumps_max = 0, frames_with_jumps = 0, jumps_sum = 0;
  for (const TwinFrame& f : r.frames) {
    jumps_max = std::max(jumps_max, static_cast<double>(f.resting_on_another));
    frames_with_jumps += f.resting_on_another > 0 ? 1 : 0;
    jumps_sum += f.resting_on_another;
    if (!f.has_static || f.time < kStripesFormed) continue;
    in += f.in_stripes;
    in_static += f.in_stripes_static;
    outside += f.outside;
    outside_static += f.outside_static;
  }
  const double share_in = in > 0 ? in_static / in : NAN, share_out = outside > 0 ? outside_static / outside : NAN;
  j["moving_with_floor"]["share_in_stripes"] = share_in;
  j["moving_with_floor"]["share_outside_stripes"] = share_out;
  j["jump_overs"]["most_spheres_on_others_in_a_frame"] = jumps_max;
  j["jump_overs"]["share_of_frames_with_any"] = frames_with_jumps / static_cast<double>(r.frames.size());
  j["jump_overs"]["mean_per_frame"] = jumps_sum / static_cast<double>(r.frames.size());

  // Data behind it.
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < r.frames.size(); ++k) {
    const TwinFrame& f = r.frames[k];
    std::string centres;
    for (const Stripe& s : f.stripes) {
      if (!centres.empty()) centres += ';';
      centres += io::csv_number(s.center);
    }
    rows.push_back({io::csv_number(f.time), std::to_string(f.stripes.size()),
                    f.camera_stripes >= 0 ? std::to_string(f.camera_stripes) : "", std::to_string(f.resting_on_another),
                    f.has_static ? std::to_string(f.in_stripes) : "", f.has_static ? std::to_string(f.in_stripes_static) : "",
                    f.has_static ? std::to_string(f.outside) : "", f.has_static ? std::to_string(f.outside_static) : "",
                    io::csv_number(drift[k]), centres});
  }
  io::write_csv(out / "stripes.csv",
                {"time_s", "stripes", "camera_stripes", "spheres_on_others", "in_stripes", "in_stripes_kept_place",
                 "outside", "outside_kept_place", "drift_m", "stripe_centres_m"},
                rows);
  std::vector<std::string> header{"time_s"};
  for (std::size_t c = 0; c < r.map_cells; ++c) header.push_back("x_" + io::csv_number((c + 0.5) * r.length / r.map_cells) + "_m");
  std::vector<std::vector<std::string>> map_rows;
  for (std::size_t k = 0; k < r.map_times.size(); ++k) {
    std::vector<std::string> row{io::csv_number(r.map_times[k])};
    for (std::size_t c = 0; c < r.map_cells; ++c) row.push_back(io::csv_number(r.map[k * r.map_cells + c]));
    map_rows.push_back(std::move(row));
  }
  io::write_csv(out / "density_map.csv", header, map_rows);
  if (r.options.figures) write_figures(r, out, j);

  std::string md = "# The experiment's twin beside the experiment (thesis 2.2.6)\n\n";
  md += "Run `" + r.options.run_dir.string() + "`: " + std::to_string(r.particles) + " spheres, " +
        std::to_string(r.frames.size()) + " frames from " + r.source + ", " + num(last, "%.1f") +
        " s recorded after the recording start at t = " + num(r.recording_start, "%g") + " s of the run" +
        (last < kObservedCounts.back().time ? " (the run has not reached the hour: later rows are empty)" : "") +
        ".\nStripes: runs of n(x)/N above " + num(r.options.stripe_factor, "%g") + " x its mean on " +
        num(r.options.cell_width * 1e3, "%g") + " mm cells, at least " + num(r.options.stripe_min_width * 1e3, "%g") +
        " mm wide; density = the binning-free profile (appendix A), camera = the frame drawn as the camera saw it and "
        "taken through `image-profile`'s pipeline (every " + std::to_string(r.options.camera_every) + "th frame).\n\n";
  md += "| observation | experiment | twin (density) | twin (camera) |\n|---|---|---|---|\n" + count_rows;
  md += "| stripes in the end zones (0-0.1, 0.4-0.5 m), share of all stripe sightings after 10 s | none lasting | " +
        num(end_share) + " (the zones are " + num(end_length_share) + " of the length) | |\n";
  const auto cm = [](double v) { return std::isfinite(v) ? num(v * 100, "%.2f") + " cm" : std::string("no stripes"); };
  md += "| common drift of the stripes, 10-" + num(std::min(kDriftUntil, last), "%.0f") + " s | ~" +
        num(kObservedDrift * 100, "%g") + " cm | " + cm(early) + " | |\n";
  md += "| drift after 200 s | stationary | " + (last > kDriftUntil ? cm(later) : std::string("not reached")) + " | |\n";
  md += "| spheres in stripes keeping their place over a period | static | " + num(share_in) + " | |\n";
  md += "| spheres outside stripes keeping their place | gas-like | " + num(share_out) + " | |\n";
  md += "| spheres lying on others (centre above 2R for over 0.5 s), most in a frame | never seen | " + num(jumps_max, "%g") + " | |\n\n";
  md += "Figures: `stripes_vs_time.png` (counts, with the experiment's four), `density_evolution_{1,2,3}.png` "
        "(fig. 2.16's three pieces), `frames_first_5s.png` (fig. 2.12), `frames_start_end.png` (fig. 2.15); "
        "data: `stripes.csv`, `density_map.csv`; numbers: `experiment.json`.\n";
  io::write_text_atomic(out / "report.md", md);
  io::write_text_atomic(out / "experiment.json", j.dump());
  return j;
}

}  // namespace shakebox::analysis
