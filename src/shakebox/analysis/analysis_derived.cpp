// Results derived from the per-snapshot records (thesis 3.5.4): the stroboscopic stripe
// history with merges, splits and onset; the space-time maps on a regular time grid, NaN
// where a snapshot is missing; and D(t) of several samples averaged at equal times.
#include <algorithm>
#include <cmath>
#include <map>

#include "shakebox/analysis/analysis_results.hpp"
#include "shakebox/analysis/msd.hpp"

namespace shakebox::analysis {

// D(t) of every run averaged at equal times (bins one interval wide).
MsdResult average_series(const std::vector<const MsdSeries*>& runs, const std::string& name, double interval,
                         std::size_t classes) {
  struct Sum { double t = 0, d = 0; int n = 0; std::vector<double> c; std::vector<int> cn; };
  std::map<long long, Sum> bins;
  for (const MsdSeries* s : runs) {
    for (const MsdSample& m : s->samples()) {
      Sum& b = bins[std::llround(m.time / interval)];
      b.c.resize(classes, 0.0);
      b.cn.resize(classes, 0);
      b.t += m.time;
      b.d += m.d;
      ++b.n;
      for (std::size_t k = 0; k < std::min(classes, m.d_by_class.size()); ++k) {
        if (std::isfinite(m.d_by_class[k])) { b.c[k] += m.d_by_class[k]; ++b.cn[k]; }
      }
    }
  }
  MsdResult out;
  out.interval_name = name;
  out.interval = interval;
  out.d_by_class.resize(classes);
  for (const auto& [key, b] : bins) {
    out.time.push_back(b.t / b.n);
    out.d.push_back(b.d / b.n);
    out.samples.push_back(b.n);
    for (std::size_t k = 0; k < classes; ++k) out.d_by_class[k].push_back(b.cn[k] > 0 ? b.c[k] / b.cn[k] : NAN);
  }
  return out;
}

void derive_stripe_history(AnalysisResults& r) {
  const auto& sel = r.selection.frames;
  std::vector<double> gaps;
  for (std::size_t k = 0; k < sel.size(); ++k) {
    const FrameRecord& f = r.frames[sel[k]];
    r.strobe_time.push_back(f.time);
    r.strobe_count.push_back(static_cast<int>(f.stripes.size()));
    if (k > 0) {
      gaps.push_back(f.time - r.frames[sel[k - 1]].time);
      auto e = match_stripes(r.frames[sel[k - 1]].stripes, f.stripes, f.time, r.run.box.length[0]);
      r.events.insert(r.events.end(), e.begin(), e.end());
    }
  }
  if (!gaps.empty()) {
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
    r.frame_spacing = gaps[gaps.size() / 2];
  }
  const double period = r.run.period();
  const int frames_per_period = period > 0.0 && r.frame_spacing > 0.0
                                    ? std::max(1, static_cast<int>(std::lround(period / r.frame_spacing)))
                                    : 1;
  r.onset = onset_time(r.strobe_time, r.strobe_count, 2, r.options.onset_periods * frames_per_period);
  const int window = std::max(r.options.final_periods, 1) * frames_per_period;
  for (std::size_t k = sel.size() > static_cast<std::size_t>(window) ? sel.size() - static_cast<std::size_t>(window) : 0;
       k < sel.size(); ++k) {
    r.final_frames.push_back(sel[k]);
  }
}

// Rows of the maps: the selected frames placed on a regular grid of one frame spacing.
void build_maps(AnalysisResults& r) {
  for (std::size_t c = 0; c < r.cells; ++c) r.map_x.push_back((static_cast<double>(c) + 0.5) * r.cell_width);
  const auto& sel = r.selection.frames;
  const double t0 = r.frames[sel.front()].time;
  std::vector<long long> row(sel.size());
  const bool regular = r.selection.stroboscopic && r.frame_spacing > 0.0;
  for (std::size_t k = 0; k < sel.size(); ++k) {
    row[k] = regular ? std::llround((r.frames[sel[k]].time - t0) / r.frame_spacing) : static_cast<long long>(k);
  }
  const auto rows = static_cast<std::size_t>(row.back() + 1);
  for (std::size_t k = 0; k < rows; ++k) {
    r.map_time.push_back(regular ? t0 + static_cast<double>(k) * r.frame_spacing : r.frames[sel[k]].time);
  }
  r.map_density.assign(rows * r.cells, NAN);
  r.map_covered.assign(rows * r.cells, NAN);
  for (std::size_t k = 0; k < sel.size(); ++k) {
    const FrameRecord& f = r.frames[sel[k]];
    const auto offset = static_cast<std::size_t>(row[k]) * r.cells;
    std::copy(f.density.begin(), f.density.end(), r.map_density.begin() + static_cast<long>(offset));
    std::copy(f.covered.begin(), f.covered.end(), r.map_covered.begin() + static_cast<long>(offset));
  }
}

}  // namespace shakebox::analysis
