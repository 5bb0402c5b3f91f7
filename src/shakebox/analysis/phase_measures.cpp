// One pass over a run's snapshots: the stroboscopic frames give stripes, contrast and the
// small map; every snapshot of the last periods gives contacts, the share off the floor
// and the velocity spread. Contacts are found on a grid of columns two radii wide.
#include "shakebox/analysis/phase_measures.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "shakebox/analysis/density_profile.hpp"
#include "shakebox/analysis/run_directory.hpp"
#include "shakebox/analysis/stripe_tracking.hpp"
#include "shakebox/analysis/stripes.hpp"
#include "shakebox/analysis/tray_frame.hpp"
#include "shakebox/core/snapshot.hpp"
#include "shakebox/io/h5md.hpp"

namespace shakebox::analysis {
namespace {


std::vector<double> density_cells(const core::Snapshot& s, double cell_width, std::size_t* cells_out = nullptr) {
  const double length = s.box.length[0];
  const auto cells = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(length / cell_width)));
  if (cells_out != nullptr) *cells_out = cells;
  auto d = count_profile(s.x, s.radius, length, s.box.periodic[0]).cell_average(cells);
  const double n = static_cast<double>(std::max<std::size_t>(1, s.size()));
  for (double& v : d) v /= n;
  return d;
}

// Stripes of the last frame that can be followed back, by overlap, through every frame.
int persistent(const std::vector<std::vector<Stripe>>& frames, double length) {
  if (frames.empty()) return 0;
  int count = 0;
  for (const Stripe& last : frames.back()) {
    std::vector<Stripe> current{last};
    for (std::size_t k = frames.size() - 1; k-- > 0 && !current.empty();) {
      std::vector<Stripe> before;
      for (const Stripe& s : frames[k]) {
        if (std::any_of(current.begin(), current.end(), [&](const Stripe& c) { return stripes_overlap(s, c, length); })) {
          before.push_back(s);
        }
      }
      current = std::move(before);
    }
    if (!current.empty()) ++count;
  }
  return count;
}

}  // namespace

double contacts_per_particle(const core::Snapshot& s) {
  const std::size_t n = s.size();
  if (n == 0) return 0.0;
  const double r_max = *std::max_element(s.radius.begin(), s.radius.end());
  const double lx = s.box.length[0], ly = s.box.length[1];
  const double size = 2.0 * r_max;
  const int nx = std::max(1, static_cast<int>(lx / size)), ny = std::max(1, static_cast<int>(ly / size));
  const auto cell_of = [&](double c, double l, int cells, int axis) {
    const double w = s.box.wrap(c, axis);
    return std::clamp(static_cast<int>(w / l * cells), 0, cells - 1);
  };
  std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(nx * ny));
  std::vector<int> cx(n), cy(n);
  for (std::size_t i = 0; i < n; ++i) {
    cx[i] = cell_of(s.x[i], lx, nx, 0);
    cy[i] = cell_of(s.y[i], ly, ny, 1);
    cells[static_cast<std::size_t>(cy[i] * nx + cx[i])].push_back(i);
  }
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // Each neighbouring column once, even on a grid of fewer than three columns.
    int seen[9];
    int used = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      int y = cy[i] + dy;
      if (y < 0 || y >= ny) {
        if (!s.box.periodic[1]) continue;
        y = (y + ny) % ny;
      }
      for (int dx = -1; dx <= 1; ++dx) {
        int x = cx[i] + dx;
        if (x < 0 || x >= nx) {
          if (!s.box.periodic[0]) continue;
          x = (x + nx) % nx;
        }
        const int c = y * nx + x;
        if (std::find(seen, seen + used, c) != seen + used) continue;
        seen[used++] = c;
        for (std::size_t j : cells[static_cast<std::size_t>(c)]) {
          if (j <= i) continue;
          const double ddx = s.box.minimum_image(s.x[j] - s.x[i], 0);
          const double ddy = s.box.minimum_image(s.y[j] - s.y[i], 1);
          const double ddz = s.z[j] - s.z[i];
          const double reach = s.radius[i] + s.radius[j];
          if (ddx * ddx + ddy * ddy + ddz * ddz < reach * reach) ++pairs;
        }
      }
    }
  }
  return 2.0 * static_cast<double>(pairs) / static_cast<double>(n);
}

double off_floor_share(const core::Snapshot& s, double fraction) {
  if (s.size() == 0) return 0.0;
  std::size_t off = 0;
  for (std::size_t i = 0; i < s.size(); ++i) off += s.z[i] - s.radius[i] > fraction * s.radius[i] ? 1 : 0;
  return static_cast<double>(off) / static_cast<double>(s.size());
}

double velocity_spread(const core::Snapshot& s) {
  const std::size_t n = s.size();
  if (n == 0) return 0.0;
  double mx = 0.0, my = 0.0, mz = 0.0, m = 0.0;
  std::vector<double> mass(n);
  for (std::size_t i = 0; i < n; ++i) {
    mass[i] = s.radius[i] * s.radius[i] * s.radius[i];  // uniform density: proportional to the mass
    mx += mass[i] * s.vx[i];
    my += mass[i] * s.vy[i];
    mz += mass[i] * s.vz[i];
    m += mass[i];
  }
  mx /= m;
  my /= m;
  mz /= m;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = s.vx[i] - mx, dy = s.vy[i] - my, dz = s.vz[i] - mz;
    sum += dx * dx + dy * dy + dz * dz;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

double density_contrast(const core::Snapshot& s, double cell_width) {
  const auto d = density_cells(s, cell_width);
  const double mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
  if (!(mean > 0.0)) return 0.0;
  double var = 0.0;
  for (double v : d) var += (v - mean) * (v - mean);
  return std::sqrt(var / static_cast<double>(d.size())) / mean;
}

double random_contrast(const core::Snapshot& s, double cell_width, int draws) {
  std::mt19937_64 rng(20120101);
  std::uniform_real_distribution<double> u(0.0, s.box.length[0]);
  core::Snapshot r = s;
  double sum = 0.0;
  for (int k = 0; k < draws; ++k) {
    for (double& x : r.x) x = u(rng);
    sum += density_contrast(r, cell_width);
  }
  return draws > 0 ? sum / draws : 0.0;
}

PhaseMeasures measure_phase(const std::filesystem::path& run_dir, const PhaseMeasureOptions& o) {
  const RunInfo run = read_run_info(run_dir);
  const auto files = list_snapshots(run_dir);
  std::vector<double> time;
  for (const auto& f : files) time.push_back(run.time_of(f.step));
  PhaseMeasures m;
  m.amplitude = run.amplitude;
  m.angular_frequency = run.angular_frequency;
  const double length = run.box.length[0];
  if (files.empty()) throw std::runtime_error(run_dir.string() + ": no snapshots");

  const PhaseSelection strobe = select_stroboscopic(time, run);
  std::vector<bool> is_frame(files.size(), false);
  for (std::size_t k : strobe.frames) is_frame[k] = true;
  const double period = run.period() > 0.0 ? run.period() : 1.0;
  // The last periods, but never more than the second half of the run.
  const double half = 0.5 * (time.front() + time.back());
  const double window_begin = std::max(time.back() - (o.final_periods - 0.5) * period, half);
  std::size_t last_frames_begin = strobe.frames.size() > static_cast<std::size_t>(o.final_periods)
                                      ? strobe.frames.size() - static_cast<std::size_t>(o.final_periods)
                                      : 0;
  while (last_frames_begin + 1 < strobe.frames.size() && time[strobe.frames[last_frames_begin]] < half) ++last_frames_begin;

  std::vector<std::vector<Stripe>> final_stripes;
  double contrast_sum = 0.0, contacts_sum = 0.0, off_sum = 0.0, spread_sq_sum = 0.0;
  bool have_initial = false;
  std::size_t map_cells = 0, frame_index = 0;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const bool frame = is_frame[k];
    const bool in_frames_window = frame && frame_index >= last_frames_begin;
    const bool in_window = time[k] >= window_begin;
    if (frame) ++frame_index;
    if (!frame && !in_window && have_initial) continue;
    core::Snapshot s;
    try {
      s = io::read_h5md(files[k].path);
    } catch (const std::exception&) {
      continue;
    }
    to_tray_frame(s);
    if (s.size() == 0) continue;
    ++m.snapshots;
    m.particles = s.size();
    if (!have_initial) {
      m.contrast_initial = density_contrast(s, o.contrast_cell_width);
      m.contacts_initial = contacts_per_particle(s);
      have_initial = true;
    }
    if (frame) {
      ++m.frames;
      const auto map_row = density_cells(s, o.map_cell_width, &map_cells);
      m.map_time.push_back(s.time);
      m.map_density.insert(m.map_density.end(), map_row.begin(), map_row.end());
      if (in_frames_window) {
        if (m.final_frames == 0) m.contrast_random = random_contrast(s, o.contrast_cell_width);
        ++m.final_frames;
        const auto d = density_cells(s, o.cell_width);
        m.stripe_threshold = threshold_above_mean(d, o.stripe_factor);
        final_stripes.push_back(find_stripes(d, length, run.box.periodic[0], {m.stripe_threshold, o.stripe_min_width}));
        contrast_sum += density_contrast(s, o.contrast_cell_width);
        m.final_time = s.time;
      }
    }
    if (in_window) {
      ++m.final_snapshots;
      contacts_sum += contacts_per_particle(s);
      off_sum += off_floor_share(s, o.off_floor_fraction);
      const double v = velocity_spread(s);
      spread_sq_sum += v * v;
    }
  }
  if (m.snapshots == 0) throw std::runtime_error(run_dir.string() + ": no readable snapshot");
  for (std::size_t c = 0; c < map_cells; ++c) m.map_x.push_back((static_cast<double>(c) + 0.5) * length / map_cells);
  if (m.final_frames > 0) {
    double count = 0.0, seen = 0.0;
    for (const auto& f : final_stripes) {
      count += static_cast<double>(f.size());
      seen += f.empty() ? 0.0 : 1.0;
    }
    m.stripes_final_mean = count / static_cast<double>(m.final_frames);
    m.stripes_seen_share = seen / static_cast<double>(m.final_frames);
    m.persistent_stripes = persistent(final_stripes, length);
    m.contrast_final = contrast_sum / static_cast<double>(m.final_frames);
  }
  m.contrast_ratio = m.contrast_initial > 0.0 ? m.contrast_final / m.contrast_initial : 0.0;
  m.contrast_excess = m.contrast_random > 0.0 ? m.contrast_final / m.contrast_random : 0.0;
  if (m.final_snapshots > 0) {
    const double n = static_cast<double>(m.final_snapshots);
    m.contacts_final = contacts_sum / n;
    m.off_floor_share = off_sum / n;
    m.velocity_spread = std::sqrt(spread_sq_sum / n);
  }
  const double speed = run.amplitude * run.angular_frequency;
  m.velocity_spread_relative = speed > 0.0 ? m.velocity_spread / speed : 0.0;
  return m;
}

io::Json to_json(const PhaseMeasures& m) {
  io::Json j = io::Json::object();
  j["particles"] = m.particles;
  j["snapshots"] = m.snapshots;
  j["frames"] = m.frames;
  j["final_frames"] = m.final_frames;
  j["final_snapshots"] = m.final_snapshots;
  j["final_time_s"] = m.final_time;
  j["amplitude_m"] = m.amplitude;
  j["angular_frequency_rad_per_s"] = m.angular_frequency;
  j["stripe_threshold"] = m.stripe_threshold;
  j["stripes_final_mean"] = m.stripes_final_mean;
  j["stripes_seen_share"] = m.stripes_seen_share;
  j["persistent_stripes"] = m.persistent_stripes;
  j["contrast_initial"] = m.contrast_initial;
  j["contrast_final"] = m.contrast_final;
  j["contrast_ratio"] = m.contrast_ratio;
  j["contrast_random"] = m.contrast_random;
  j["contrast_excess"] = m.contrast_excess;
  j["contacts_initial"] = m.contacts_initial;
  j["contacts_final"] = m.contacts_final;
  j["off_floor_share"] = m.off_floor_share;
  j["velocity_spread_m_per_s"] = m.velocity_spread;
  j["velocity_spread_relative"] = m.velocity_spread_relative;
  return j;
}

PhaseMeasures phase_measures_from_json(const io::Json& j) {
  const auto num = [&](const char* key) {
    const io::Json* v = j.find(key);
    return v != nullptr && v->is_number() ? v->as_number() : 0.0;
  };
  PhaseMeasures m;
  m.particles = static_cast<std::size_t>(num("particles"));
  m.snapshots = static_cast<std::size_t>(num("snapshots"));
  m.frames = static_cast<std::size_t>(num("frames"));
  m.final_frames = static_cast<std::size_t>(num("final_frames"));
  m.final_snapshots = static_cast<std::size_t>(num("final_snapshots"));
  m.final_time = num("final_time_s");
  m.amplitude = num("amplitude_m");
  m.angular_frequency = num("angular_frequency_rad_per_s");
  m.stripe_threshold = num("stripe_threshold");
  m.stripes_final_mean = num("stripes_final_mean");
  m.stripes_seen_share = num("stripes_seen_share");
  m.persistent_stripes = static_cast<int>(num("persistent_stripes"));
  m.contrast_initial = num("contrast_initial");
  m.contrast_final = num("contrast_final");
  m.contrast_ratio = num("contrast_ratio");
  m.contrast_random = num("contrast_random");
  m.contrast_excess = num("contrast_excess");
  m.contacts_initial = num("contacts_initial");
  m.contacts_final = num("contacts_final");
  m.off_floor_share = num("off_floor_share");
  m.velocity_spread = num("velocity_spread_m_per_s");
  m.velocity_spread_relative = num("velocity_spread_relative");
  return m;
}

}  // namespace shakebox::analysis
