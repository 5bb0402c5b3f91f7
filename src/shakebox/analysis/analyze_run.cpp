// One streaming pass over a run's snapshots (thesis 3.5.4-3.5.5): per snapshot the exact
// density profile (appendix A) reduced to cell averages, the stripes and who is in them,
// the tracer, and D(t) from pairs one period and half a period apart (eqs. 3.30-3.31).
#include "shakebox/analysis/analyze_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "shakebox/analysis/analysis_results.hpp"
#include "shakebox/analysis/density_profile.hpp"
#include "shakebox/analysis/msd.hpp"
#include "shakebox/analysis/tray_frame.hpp"
#include "shakebox/core/input_error.hpp"
#include "shakebox/core/snapshot.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/h5md.hpp"
#include "shakebox/io/limits.hpp"
#include "shakebox/scenario/tray/camera_output.hpp"

namespace shakebox::analysis {
namespace {

constexpr int kCoveredSamplesPerCell = 4;  // midpoint rule inside each cell

// Why a readable snapshot does not belong to this run, or empty if it does.
std::string foreign_reason(const core::Snapshot& s, const RunInfo& run, std::size_t particles) {
  if (s.size() == 0) return "holds no particles";
  if (s.radius.size() != s.size() || s.y.size() != s.size() || s.z.size() != s.size()) return "arrays differ in length";
  const std::size_t expected = particles > 0 ? particles : run.particles;
  if (expected > 0 && s.size() != expected) {
    return "holds " + std::to_string(s.size()) + " particles, the run " + std::to_string(expected);
  }
  for (std::size_t a = 0; a < 3; ++a) {
    if (std::fabs(s.box.length[a] - run.box.length[a]) > 1e-9 * run.box.length[a]) return "box differs from run.json";
  }
  return {};
}

// Reads one snapshot, or records why not.
std::optional<core::Snapshot> read_snapshot(const SnapshotFile& f, const RunInfo& run, std::size_t particles,
                                          std::vector<SkippedSnapshot>& skipped) {
  try {
    core::Snapshot s = io::read_h5md(f.path);
    to_tray_frame(s);
    if (auto why = foreign_reason(s, run, particles); !why.empty()) {
      skipped.push_back({f.path, why});
      return std::nullopt;
    }
    return s;
  } catch (const io::SnapshotError& e) {
    // SnapshotError's text starts with the file name; keep only the reason.
    std::string what = e.what();
    const std::string prefix = e.file().string() + ": ";
    if (what.starts_with(prefix)) what.erase(0, prefix.size());
    skipped.push_back({f.path, what});
  } catch (const std::exception& e) {
    skipped.push_back({f.path, e.what()});
  }
  return std::nullopt;
}

FrameRecord analyse_frame(const core::Snapshot& s, AnalysisResults& r) {
  const double length = r.run.box.length[0], width = r.run.box.length[1];
  const bool periodic = r.run.box.periodic[0];
  const double n = static_cast<double>(s.size());
  FrameRecord f;
  f.time = s.time;
  std::vector<double> density = count_profile(s.x, s.radius, length, periodic).cell_average(r.cells);
  for (double& v : density) v /= n;
  const auto fine = covered_fraction(s.x, s.radius, length, width, periodic, r.cells * kCoveredSamplesPerCell);
  f.density.assign(density.begin(), density.end());
  f.covered.resize(r.cells);
  for (std::size_t c = 0; c < r.cells; ++c) {
    double sum = 0.0;
    for (int k = 0; k < kCoveredSamplesPerCell; ++k) sum += fine[c * kCoveredSamplesPerCell + static_cast<std::size_t>(k)];
    f.covered[c] = static_cast<float>(sum / kCoveredSamplesPerCell);
  }
  f.stripe_threshold = threshold_above_mean(density, r.options.stripe_factor);
  f.stripes = find_stripes(density, length, periodic, {f.stripe_threshold, r.options.stripe_min_width});

  // Which stripe each cell belongs to, then each sphere by the cell of its centre.
  std::vector<int> owner(r.cells, -1);
  for (std::size_t k = 0; k < f.stripes.size(); ++k) {
    const auto first = static_cast<std::size_t>(std::llround(f.stripes[k].begin / r.cell_width));
    const auto count = static_cast<std::size_t>(std::llround(f.stripes[k].width / r.cell_width));
    for (std::size_t c = 0; c < count; ++c) owner[(first + c) % r.cells] = static_cast<int>(k);
  }
  f.stripe_particles.assign(f.stripes.size(), 0);
  f.radius_hist_stripes.assign(r.radius_hist_all.size(), 0);
  const double r_lo = r.radius_edges.front(), r_hi = r.radius_edges.back();
  const auto bins = r.radius_hist_all.size();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = std::clamp(r.run.box.wrap(s.x[i], 0), 0.0, length);
    const auto cell = std::min(static_cast<std::size_t>(x / r.cell_width), r.cells - 1);
    const int k = owner[cell];
    if (k < 0) continue;
    ++f.stripe_particles[static_cast<std::size_t>(k)];
    ++f.particles_in_stripes;
    f.radius_sum_stripes += s.radius[i];
    const double u = r_hi > r_lo ? (s.radius[i] - r_lo) / (r_hi - r_lo) * static_cast<double>(bins) : 0.0;
    ++f.radius_hist_stripes[std::min(static_cast<std::size_t>(std::max(u, 0.0)), bins - 1)];
  }
  return f;
}

// Fixed by the first readable snapshot: radius bins and classes, packing fraction.
void set_reference(const core::Snapshot& s, AnalysisResults& r) {
  r.particles = s.size();
  const auto [lo, hi] = std::minmax_element(s.radius.begin(), s.radius.end());
  const int bins = std::max(r.options.radius_bins, 1);
  r.radius_edges.clear();
  for (int k = 0; k <= bins; ++k) r.radius_edges.push_back(*lo + (*hi - *lo) * k / bins);
  r.radius_hist_all.assign(static_cast<std::size_t>(bins), 0);
  double sum = 0.0, area = 0.0;
  for (double radius : s.radius) {
    const double u = *hi > *lo ? (radius - *lo) / (*hi - *lo) * bins : 0.0;
    ++r.radius_hist_all[std::min(static_cast<std::size_t>(std::max(u, 0.0)), static_cast<std::size_t>(bins - 1))];
    sum += radius;
    area += std::numbers::pi * radius * radius;
  }
  const double n = static_cast<double>(s.size());
  r.radius_mean_all = sum / n;
  r.packing_fraction = area / (r.run.box.length[0] * r.run.box.length[1]);
  r.mean_density_fraction = 2.0 * sum / (n * r.run.box.length[0]);
  r.class_edges = RadiusClasses::spanning(s.radius, static_cast<std::size_t>(std::max(r.options.radius_classes, 1))).edges;
}

}  // namespace

std::string to_string(MsdInterval interval) { return interval == MsdInterval::period ? "period" : "half-period"; }

MsdInterval parse_msd_interval(const std::string& text) {
  if (text == "period") return MsdInterval::period;
  if (text == "half-period") return MsdInterval::half_period;
  throw core::InputError("--msd-interval must be 'period' or 'half-period', not '" + text + "'");
}

io::Json analyze_run(const std::filesystem::path& run_dir, const std::filesystem::path& out_dir,
                     const AnalyzeOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  if (!(options.cell_width > 0.0) || !std::isfinite(options.cell_width)) {
    throw core::InputError("--cell-width: the cell width must be positive and finite");
  }
  const auto classes_in_range = [](int v, const char* flag) {
    if (v < 1 || v > io::limits::kMaxClasses) {
      throw core::InputError(std::string(flag) + " " + std::to_string(v) + ": give 1 to " +
                             std::to_string(io::limits::kMaxClasses));
    }
  };
  classes_in_range(options.radius_classes, "--radius-classes");
  classes_in_range(options.radius_bins, "--radius-bins");
  if (!(options.stripe_factor > 1.0) || !std::isfinite(options.stripe_factor)) {
    // At or below the mean a homogeneous layer is all stripe.
    throw core::InputError("--stripe-factor must be a number above 1 (the threshold over the mean density)");
  }
  if (!std::isfinite(options.stripe_min_width) || options.stripe_min_width < 0.0) {
    throw core::InputError("--stripe-min-width must be finite and >= 0");
  }
  AnalysisResults r;
  r.run = read_run_info(run_dir);
  // Refused before the maps (cells x snapshots) are allocated.
  if (const double cells = r.run.box.length[0] / options.cell_width; cells > io::limits::kMaxGridCells) {
    throw core::InputError("--cell-width " + io::limits::amount(options.cell_width) + " m: " +
                           io::limits::amount(cells) + " cells along the tray; at most " +
                           io::limits::amount(io::limits::kMaxGridCells));
  }
  r.options = options;
  r.out_dir = out_dir;
  r.cells = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(r.run.box.length[0] / options.cell_width)));
  r.cell_width = r.run.box.length[0] / static_cast<double>(r.cells);
  const double period = r.run.period();
  const double tolerance = 0.02 * period;  // snapshot times are steps, within dt of the phase

  const auto files = list_snapshots(run_dir);
  r.snapshot_files = files.size();
  std::optional<MsdSeries> by_period, by_half;
  std::vector<MsdSeries> sample_series;
  for (const SnapshotFile& file : files) {
    auto s = read_snapshot(file, r.run, r.particles, r.skipped);
    if (!s) continue;
    if (r.frames.empty()) {
      set_reference(*s, r);
      const RadiusClasses classes{r.class_edges};
      if (period > 0.0) {
        by_period.emplace(period, tolerance, r.run.box, classes);
        by_half.emplace(0.5 * period, tolerance, r.run.box, classes);
      }
    }
    FrameRecord f = analyse_frame(*s, r);
    f.file = file.path;
    r.frames.push_back(std::move(f));
    if (by_period) { by_period->add(*s); by_half->add(*s); }
    const std::ptrdiff_t tracer = follow_tracer(*s, options.tracer_id, r.run.box, r.tracer);
    if (tracer >= 0) {
      r.tracer_radius = s->radius[static_cast<std::size_t>(tracer)];
      r.tracer_found = true;
    }
  }
  if (r.frames.empty()) {
    std::string why = files.empty() ? "no snapshots/snapshot_*.h5 files"
                                    : std::to_string(files.size()) + " skipped, first: " + r.skipped.front().file.string() +
                                          ": " + r.skipped.front().reason;
    throw core::InputError("no readable snapshot in " + (run_dir / "snapshots").string() + " (" + why + ")");
  }

  std::vector<double> times;
  for (const auto& f : r.frames) times.push_back(f.time);
  r.selection = select_stroboscopic(times, r.run);
  derive_stripe_history(r);
  try {
    r.final_snapshot = io::read_h5md(r.frames[r.selection.frames.back()].file);
    to_tray_frame(r.final_snapshot);
  } catch (const std::exception& e) {
    r.warnings.push_back(std::string("final snapshot vanished while analysing: ") + e.what());
  }

  r.sample_final_counts.push_back(static_cast<int>(r.frames[r.selection.frames.back()].stripes.size()));

  // Further samples of the same configuration: their D(t) joins the average, and the
  // stripes of their last snapshot at the selected phase the final count over samples.
  for (const auto& sample : options.samples) {
    const RunInfo other = read_run_info(sample);
    if (!(period > 0.0)) break;
    MsdSeries p(period, tolerance, other.box, RadiusClasses{r.class_edges});
    MsdSeries h(0.5 * period, tolerance, other.box, RadiusClasses{r.class_edges});
    std::optional<core::Snapshot> last;
    for (const SnapshotFile& file : list_snapshots(sample)) {
      auto s = read_snapshot(file, other, r.particles, r.skipped);
      if (!s) continue;
      p.add(*s);
      h.add(*s);
      const double miss = std::fabs(std::remainder(other.tray_phase(s->time) - r.selection.phase, 2.0 * std::numbers::pi));
      if (!r.selection.stroboscopic || miss <= 0.1) last = std::move(s);
    }
    sample_series.push_back(std::move(p));
    sample_series.push_back(std::move(h));
    r.samples_used.push_back(sample);
    if (last) r.sample_final_counts.push_back(static_cast<int>(analyse_frame(*last, r).stripes.size()));
  }
  if (by_period) {
    std::vector<const MsdSeries*> periods{&*by_period}, halves{&*by_half};
    for (std::size_t k = 0; k + 1 < sample_series.size(); k += 2) {
      periods.push_back(&sample_series[k]);
      halves.push_back(&sample_series[k + 1]);
    }
    const std::size_t classes = r.class_edges.size() - 1;
    r.msd_period = average_series(periods, "period", period, classes);
    r.msd_half = average_series(halves, "half-period", 0.5 * period, classes);
    if (by_period->mismatched_pairs() + by_half->mismatched_pairs() > 0) {
      r.warnings.push_back("D(t): snapshot pairs with different particle ids were left out");
    }
  } else {
    r.notes.push_back("the tray is not shaken (omega = 0): no period, so no D(t)");
  }
  r.msd_used = options.msd_interval;
  if (r.msd_used == MsdInterval::half_period && r.msd_half.empty()) {
    if (!r.msd_period.empty()) r.msd_used = MsdInterval::period;
    r.notes.push_back(
        "D(t) between opposite turning points needs a snapshot at every turning point (set "
        "output.snapshot_turning_points = 1 in the run's config); this run has one per period, so D(t) is "
        "taken over full periods instead");
  }
  build_maps(r);
  if (!r.msd().empty()) {
    for (const auto& w : options.plateau_windows) r.plateaus.push_back(fit_plateau(r.msd().time, r.msd().d, w.t_begin, w.t_end));
    r.autocorrelation_raw = autocorrelation(r.msd().d);
    r.autocorrelation_normalised = autocorrelation_normalised(r.msd().d);
  } else {
    r.plateaus.assign(options.plateau_windows.size(), std::nullopt);
  }
  if (!r.tracer_found) r.warnings.push_back("tracer id " + std::to_string(options.tracer_id) + " not found");
  // A run with output.camera keeps most of its frames as positions only: what is read
  // here are its full snapshots, a few of them.
  if (const auto batches = scenario::CameraRecorder::batches(run_dir); !batches.empty()) {
    r.notes.push_back("this run keeps its frames in " + std::to_string(batches.size()) +
                      " camera batches (output.camera), positions only; analyze reads its " +
                      std::to_string(files.size()) + " full snapshots, `shakebox experiment` reads every frame");
  }

  write_analysis_data(r);
  if (options.figures) write_analysis_figures(r);
  r.data_files.push_back("analysis.json");
  r.data_files.push_back("report.md");
  r.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  io::Json json = analysis_json(r);
  write_analysis_report(r, json);
  io::write_text_atomic(out_dir / "analysis.json", json.dump() + "\n");
  return json;
}

}  // namespace shakebox::analysis
