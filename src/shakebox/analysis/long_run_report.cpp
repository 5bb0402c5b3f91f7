// `shakebox long-run RUN_DIR`: one pass over the stroboscopic snapshots (one per period),
// then the stripe tracks with their lifetimes and the map's autocorrelation, written as
// long_run.json, stripe_tracks.csv, stripe_count.csv, density_autocorrelation.csv,
// density_map.h5 and tracer.csv, and the figures stripe_tracks.png, stripe_lifetimes.png,
// density_autocorrelation.png, density_map_split.png and tracer.png.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "shakebox/analysis/density_profile.hpp"
#include "shakebox/analysis/long_run.hpp"
#include "shakebox/io/space_time_map_file.hpp"
#include "shakebox/analysis/run_directory.hpp"
#include "shakebox/analysis/tray_frame.hpp"
#include "shakebox/core/snapshot.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/csv.hpp"
#include "shakebox/io/figure.hpp"
#include "shakebox/io/h5md.hpp"

namespace shakebox::analysis {

namespace {

struct Stats {
  double mean = NAN, median = NAN, std = NAN, max = NAN;
  std::size_t n = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  s.median = v.size() % 2 == 1 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  double sq = 0.0;
  for (double x : v) sq += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0.0;
  s.max = v.back();
  return s;
}

io::Json stats_json(const Stats& s) {
  io::Json j = io::Json::object();
  j["n"] = s.n;
  j["mean_s"] = s.mean;
  j["median_s"] = s.median;
  j["std_s"] = s.std;
  j["max_s"] = s.max;
  return j;
}

}  // namespace

io::Json analyse_long_run(const std::filesystem::path& run_dir, const std::filesystem::path& out_dir,
                          const LongRunOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  const RunInfo run = read_run_info(run_dir);
  const auto files = list_snapshots(run_dir);
  std::vector<double> all_times;
  for (const auto& f : files) all_times.push_back(run.time_of(f.step));
  const PhaseSelection strobe = select_stroboscopic(all_times, run);
  const double length = run.box.length[0];
  const bool periodic = run.box.periodic[0];
  const auto cells = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(length / o.cell_width)));
  const auto map_cells = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(length / o.map_cell_width)));

  std::vector<double> time;
  std::vector<std::vector<Stripe>> frames;
  std::vector<std::vector<float>> rows;
  std::vector<TracerPoint> tracer;
  std::size_t skipped = 0;
  for (std::size_t k : strobe.frames) {
    core::Snapshot s;
    try {
      s = io::read_h5md(files[k].path);
    } catch (const std::exception&) {
      ++skipped;
      continue;
    }
    to_tray_frame(s);
    if (s.size() == 0) {
      ++skipped;
      continue;
    }
    const auto profile = count_profile(s.x, s.radius, length, periodic);
    auto d = profile.cell_average(cells);
    auto m = profile.cell_average(map_cells);
    const double n = static_cast<double>(s.size());
    for (double& v : d) v /= n;
    std::vector<float> row(map_cells);
    for (std::size_t c = 0; c < map_cells; ++c) row[c] = static_cast<float>(m[c] / n);
    if (time.empty() || s.time - time.front() <= o.tracer_until) follow_tracer(s, o.tracer_id, run.box, tracer);
    time.push_back(s.time);
    frames.push_back(find_stripes(d, length, periodic, {threshold_above_mean(d, o.stripe_factor), o.stripe_min_width}));
    rows.push_back(std::move(row));
  }
  if (time.empty()) throw std::runtime_error(run_dir.string() + ": no readable snapshot at the stroboscopic phase");
  const double period = run.period() > 0.0 ? run.period() : (time.size() > 1 ? time[1] - time[0] : 1.0);
  // The frames' median spacing: one period for the thesis' sampling.
  std::vector<double> gaps;
  for (std::size_t k = 1; k < time.size(); ++k) gaps.push_back(time[k] - time[k - 1]);
  std::sort(gaps.begin(), gaps.end());
  const double spacing = gaps.empty() ? period : gaps[gaps.size() / 2];

  // The map on a regular grid of the frame spacing; a missing frame is a NaN row.
  const auto grid_rows = static_cast<std::size_t>(std::llround((time.back() - time.front()) / spacing)) + 1;
  std::vector<float> map(grid_rows * map_cells, NAN);
  for (std::size_t k = 0; k < time.size(); ++k) {
    const auto r = static_cast<std::size_t>(std::llround((time[k] - time.front()) / spacing));
    if (r < grid_rows) std::copy(rows[k].begin(), rows[k].end(), map.begin() + static_cast<std::ptrdiff_t>(r * map_cells));
  }
  const double duration = time.back() - time.front();
  const double max_lag_s = o.max_lag > 0.0 ? o.max_lag : 0.5 * duration;
  const auto max_lag = static_cast<std::size_t>(std::floor(max_lag_s / spacing));
  const auto c = map_autocorrelation(map, grid_rows, map_cells, max_lag);
  std::vector<double> lag(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) lag[k] = static_cast<double>(k) * spacing;
  const auto smooth = static_cast<std::size_t>(std::max(1.0, std::round(2.0 / spacing)));  // ~2 s either side
  const auto peak = first_maximum_after_minimum(c, smooth);
  // Where C first falls below 1/e: the correlation time of the pattern.
  std::optional<double> decay;
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (std::isfinite(c[k]) && c[k] < std::exp(-1.0)) {
      decay = lag[k];
      break;
    }
  }

  const auto tracks = track_stripes(time, frames, length);
  const double min_lifetime = o.min_lifetime > 0.0 ? o.min_lifetime : 5.0 * period;
  std::vector<double> completed, long_lived, censored;
  std::size_t merged = 0, dissolved = 0, splits = 0, births = 0;
  for (const auto& t : tracks) {
    if (t.censored()) {
      censored.push_back(t.lifetime);
    } else {
      completed.push_back(t.lifetime);
      if (t.lifetime >= min_lifetime) long_lived.push_back(t.lifetime);
    }
    merged += t.end == "merged" ? 1 : 0;
    dissolved += t.end == "dissolved" ? 1 : 0;
    splits += t.born == "split" ? 1 : 0;
    births += t.born == "birth" ? 1 : 0;
  }
  double count_sum = 0.0;
  std::vector<double> counts;
  for (const auto& f : frames) {
    counts.push_back(static_cast<double>(f.size()));
    count_sum += static_cast<double>(f.size());
  }

  std::filesystem::create_directories(out_dir);
  {
    std::vector<std::vector<std::string>> rows_csv;
    for (std::size_t k = 0; k < tracks.size(); ++k) {
      const auto& t = tracks[k];
      rows_csv.push_back({std::to_string(k), io::csv_number(t.birth), io::csv_number(t.last_seen),
                          io::csv_number(t.lifetime), t.born, t.end, std::to_string(t.frames), io::csv_number(t.mean_width),
                          io::csv_number(t.max_mass), t.censored() ? "1" : "0"});
    }
    io::write_csv(out_dir / "stripe_tracks.csv",
                  {"track", "birth_s", "last_seen_s", "lifetime_s", "born", "end", "frames", "mean_width_m", "max_mass_m",
                   "censored"},
                  rows_csv);
    io::write_csv_columns(out_dir / "stripe_count.csv", {"time_s", "stripes"}, {time, counts});
    io::write_csv_columns(out_dir / "density_autocorrelation.csv", {"lag_s", "C"}, {lag, c});
    write_tracer_csv(out_dir / "tracer.csv", tracer);
  }
  io::SpaceTimeMap whole;
  whole.value = std::move(map);
  for (std::size_t r = 0; r < grid_rows; ++r) whole.time.push_back(time.front() + static_cast<double>(r) * spacing);
  for (std::size_t cell = 0; cell < map_cells; ++cell) {
    whole.x.push_back((static_cast<double>(cell) + 0.5) * length / static_cast<double>(map_cells));
  }
  io::write_space_time_maps(out_dir / "density_map.h5", whole.time, whole.x,
                        {{"density_fraction", "1",
                          "n(x)/N: particles whose extent covers x, per particle, one row per period (NaN: no frame)",
                          &whole.value}});

  io::Json j = io::Json::object();
  j["schema"] = "shakebox.long_run/1";
  j["shakebox_version"] = SHAKEBOX_VERSION;
  j["run_dir"] = run_dir.string();
  j["out_dir"] = out_dir.string();
  j["frames"] = time.size();
  j["frames_skipped"] = skipped;
  j["stroboscopic"] = strobe.stroboscopic;
  j["first_time_s"] = time.front();
  j["last_time_s"] = time.back();
  j["frame_spacing_s"] = spacing;
  io::Json opts = io::Json::object();
  opts["cell_width_m"] = o.cell_width;
  opts["stripe_factor"] = o.stripe_factor;
  opts["stripe_min_width_m"] = o.stripe_min_width;
  opts["map_cell_width_m"] = o.map_cell_width;
  opts["max_lag_s"] = max_lag_s;
  opts["min_lifetime_s"] = min_lifetime;
  j["options"] = opts;
  j["mean_stripe_count"] = count_sum / static_cast<double>(frames.size());
  io::Json tj = io::Json::object();
  tj["tracks"] = tracks.size();
  tj["births"] = births;
  tj["splits"] = splits;
  tj["merged"] = merged;
  tj["dissolved"] = dissolved;
  tj["lifetime_completed"] = stats_json(stats(completed));
  tj["lifetime_long_lived"] = stats_json(stats(long_lived));
  tj["lifetime_censored"] = stats_json(stats(censored));
  j["stripe_lifetimes"] = tj;
  io::Json aj = io::Json::object();
  aj["lag_s"] = lag;
  aj["C"] = c;
  aj["first_maximum_lag_s"] = peak ? io::Json(lag[*peak]) : io::Json();
  aj["first_maximum_C"] = peak ? io::Json(c[*peak]) : io::Json();
  aj["decay_below_1_over_e_s"] = decay ? io::Json(*decay) : io::Json();
  j["density_autocorrelation"] = aj;
  io::Json trj = io::Json::object();
  trj["id"] = o.tracer_id;
  trj["points"] = tracer.size();
  trj["until_s"] = o.tracer_until;
  if (!tracer.empty()) {
    double lo = tracer.front().x_unwrapped, hi = lo;
    for (const auto& p : tracer) {
      lo = std::min(lo, p.x_unwrapped);
      hi = std::max(hi, p.x_unwrapped);
    }
    trj["x_unwrapped_span_m"] = hi - lo;
  }
  j["tracer"] = trj;

  io::Json figures = io::Json::array(), warnings = io::Json::array();
  if (tracer.empty()) warnings.push_back("tracer id " + std::to_string(o.tracer_id) + " not found");
  if (o.figures) {
    const auto draw_with = [&](const char* name, const auto& render) {
      try {
        render(out_dir / name);
        figures.push_back(name);
      } catch (const std::exception& e) {
        warnings.push_back(std::string("figure ") + name + " not drawn: " + e.what());
      }
    };
    const auto draw = [&](const char* name, const io::LinePlot& plot) {
      draw_with(name, [&](const std::filesystem::path& png) { io::plot_lines(plot, png); });
    };
    // Tracks: centre against time, a gap where a track crosses the periodic edge.
    char lived[64];
    std::snprintf(lived, sizeof lived, "lived at least %.3g s", min_lifetime);
    io::Series long_s{{}, {}, lived, "lines lw 1.5 lc rgb '#08519c'"};
    io::Series short_s{{}, {}, "shorter", "lines lw 0.6 lc rgb '#bbbbbb'"};
    for (const auto& t : tracks) {
      io::Series& s = t.lifetime >= min_lifetime ? long_s : short_s;
      for (std::size_t k = 0; k < t.time.size(); ++k) {
        if (k > 0 && std::fabs(t.center[k] - t.center[k - 1]) > 0.5 * length) {
          s.x.push_back(NAN);
          s.y.push_back(NAN);
        }
        s.x.push_back(t.center[k]);
        s.y.push_back(t.time[k]);
      }
      s.x.push_back(NAN);
      s.y.push_back(NAN);
    }
    // Invisible corners, so that the whole tray and the whole run are shown.
    const io::Series frame{{0.0, length}, {time.front(), time.back()}, "", "dots lc rgb 'white'"};
    draw("stripe_tracks.png", io::LinePlot{"Stripe tracks (thesis 3.5.5): centre of each stripe over time", "x [m]", "t [s]",
                                           {frame, short_s, long_s}, false, false, 1000, 800});
    // Histogram of the completed lifetimes in bins of one frame spacing x a round factor.
    Stats all = stats(completed);
    if (all.n > 0) {
      const double width = std::max(spacing, std::ceil(all.max / 40.0 / spacing) * spacing);
      std::vector<double> centre, count;
      for (double x = 0.0; x <= all.max + width; x += width) {
        centre.push_back(x + 0.5 * width);
        count.push_back(0.0);
      }
      for (double v : completed) count[std::min(count.size() - 1, static_cast<std::size_t>(v / width))] += 1.0;
      draw("stripe_lifetimes.png",
           io::LinePlot{"Lifetimes of the stripes that were born and ended within the run (" + std::to_string(all.n) +
                            " tracks, mean " + io::csv_number(std::round(all.mean * 100) / 100) + " s)",
                        "lifetime [s]", "tracks", {{centre, count, "tracks", "boxes fill solid 0.6"}}, false, false, 1000, 650});
    }
    io::LinePlot ac{"Autocorrelation of the density map n(x, t)/N (thesis fig. 3.47)", "lag [s]", "C(lag) / C(0)",
                    {{lag, c, "C", "lines lw 1.5"}}, false, false, 1000, 650};
    if (peak) ac.series.push_back({{lag[*peak]}, {c[*peak]}, "first maximum " + io::csv_number(std::round(lag[*peak] * 10) / 10) + " s", "points pt 7 ps 2"});
    draw("density_autocorrelation.png", ac);
    draw_with("density_map_split.png", [&](const std::filesystem::path& png) {
      draw_split_map(whole, o.map_panels,
                     "Density n(x)/N of the whole run, once per period, split into " + std::to_string(o.map_panels) +
                         " parts (thesis figs. 3.43, 3.45)",
                     png);
    });
    if (!tracer.empty()) {
      draw_with("tracer.png", [&](const std::filesystem::path& png) {
        draw_tracer_among_tracks(tracer, o.tracer_id, tracks, min_lifetime, length, png);
      });
    }
  }
  j["figures"] = figures;
  j["warnings"] = warnings;
  j["elapsed_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  io::write_text_atomic(out_dir / "long_run.json", j.dump());
  return j;
}

}  // namespace shakebox::analysis
