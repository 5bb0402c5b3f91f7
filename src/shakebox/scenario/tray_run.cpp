#include "shakebox/scenario/tray_run.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "shakebox/core/input_error.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/json.hpp"
#include "shakebox/io/snapshot.hpp"
#include "shakebox/scenario/sample_preparation.hpp"
#include "shakebox/scenario/shaken_tray.hpp"
#include "shakebox/sim/progress.hpp"

namespace shakebox::scenario {

namespace fs = std::filesystem;

namespace {

// run.log: appended and flushed line by line; mirrored on stderr unless quiet.
class RunLog {
 public:
  RunLog(const fs::path& file, bool quiet) : out_(file, std::ios::app), quiet_(quiet) {}
  void line(const std::string& s) {
    out_ << s << '\n';
    out_.flush();
    if (!quiet_) std::fprintf(stderr, "%s\n", s.c_str());
  }

 private:
  std::ofstream out_;
  bool quiet_;
};

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

io::Json run_description(const io::Config& c, double snapshot_interval) {
  io::Json j = io::Json::object();
  j["particles"] = c.system.particles;
  j["box"] = std::vector<double>(c.system.box.begin(), c.system.box.end());
  io::Json periodic = io::Json::array();
  if (c.system.periodic[0]) periodic.push_back("x");
  if (c.system.periodic[1]) periodic.push_back("y");
  j["periodic"] = periodic;
  j["timestep"] = c.run.timestep;
  j["duration"] = c.run.duration;
  j["shaking"]["amplitude"] = c.shaking.amplitude;
  j["shaking"]["angular_frequency"] = c.shaking.angular_frequency;
  j["shaking"]["phase"] = c.shaking.phase;
  j["snapshot_interval"] = snapshot_interval;
  j["snapshot_turning_points"] = c.output.snapshot_turning_points;
  j["seed"] = static_cast<double>(c.system.seed);
  return j;
}

void write_snapshot(const io::Config& c, const fs::path& out, const io::Snapshot& s,
                    std::vector<io::PvdEntry>& pvd) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%08lld", static_cast<long long>(s.step));
  if (c.output.h5md) io::write_h5md(out / "snapshots" / (std::string(name) + ".h5"), s);
  if (c.output.vtk) {
    io::write_vtp(out / "vtk" / (std::string(name) + ".vtp"), s);
    pvd.push_back({s.time, std::string(name) + ".vtp"});
    io::write_pvd(out / "vtk" / "snapshots.pvd", pvd);
  }
}

}  // namespace

std::vector<double> snapshot_times(double omega, double phase, int stride, double interval, double duration) {
  std::vector<double> t;
  if (interval > 0.0 || omega <= 0.0) {
    const double dt = interval > 0.0 ? interval : 1.0;
    for (double s = dt; s <= duration * (1.0 + 1e-12); s += dt) t.push_back(s);
    return t;
  }
  // Turning points: omega t + phase = pi/2 + k pi.
  const double half = std::numbers::pi / omega;
  double first = (std::numbers::pi / 2.0 - phase) / omega;
  first -= std::floor(first / half) * half;
  if (first <= 0.0) first += half;
  for (int k = 0;; k += stride) {
    const double s = first + k * half;
    if (s > duration * (1.0 + 1e-12)) break;
    t.push_back(s);
  }
  return t;
}

int resolve_threads(int requested, const io::Config& c) {
  if (requested > 0) return requested;
  if (c.run.threads > 0) return c.run.threads;
  return std::max(1, omp_get_num_procs());
}

RunResult run_tray(const io::Config& c, const RunOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  const int threads = resolve_threads(o.threads, c);
  fs::create_directories(o.out_dir / "snapshots");
  RunLog log(o.out_dir / "run.log", o.quiet);
  io::write_text_atomic(o.out_dir / "config.resolved.toml", io::resolved_toml(c));

  const double dt = c.run.timestep;
  const auto times = snapshot_times(c.shaking.angular_frequency, c.shaking.phase,
                                    c.output.snapshot_turning_points, c.output.snapshot_interval, c.run.duration);
  const double interval = times.size() > 1 ? times[1] - times[0] : c.run.duration;
  io::write_text_atomic(o.out_dir / "run.json", run_description(c, interval).dump());

  const double tc = shortest_collision_duration(c);
  log.line(format("shakebox: %g particles, dt = %g s, %g threads", c.system.particles, dt, threads));
  log.line(format("collision duration (eq. 3.19, smallest pair at the largest expected speed): %.3g s = %.1f dt",
                  tc, tc / dt));
  if (dt > tc / 15.0) {
    log.line(format("warning: dt is above 1/15 of the collision duration (%.3g s > %.3g s): contacts are "
                    "under-resolved (thesis 3.5.1 uses 1/20-1/15)", dt, tc / 15.0));
  }
  const double w = c.shaking.angular_frequency;
  const double peak = c.shaking.amplitude * w * w;
  log.line(format("shaking: A = %g m, omega = %g rad/s (%.4g Hz)", c.shaking.amplitude, w,
                  w / (2.0 * std::numbers::pi)) +
           format(", peak floor acceleration %.3g m/s^2 = %.3g g", peak,
                  c.run.gravity != 0.0 ? peak / std::fabs(c.run.gravity) : 0.0));

  io::Snapshot initial;
  if (!c.particle.empty()) {
    initial = explicit_particles(c);
    log.line(format("initial state: %g spheres from [[particle]] tables", static_cast<double>(c.particle.size())));
  } else if (!c.system.initial_state.empty()) {
    try {
      initial = io::read_h5md(c.system.initial_state);
    } catch (const io::SnapshotError& e) {
      throw core::InputError(std::string("system.initial_state: ") + e.what());
    }
    if (static_cast<int>(initial.size()) != c.system.particles) {
      throw core::InputError("system.initial_state: " + c.system.initial_state + " holds " +
                             std::to_string(initial.size()) + " particles, system.particles is " +
                             std::to_string(c.system.particles));
    }
    log.line("initial state: " + c.system.initial_state);
  } else {
    log.line(format("preparing the sample (thesis 3.5.3): seed %g, settling %g s", static_cast<double>(c.system.seed),
                    c.prepare.settling_time));
    sim::Progress settle("settling", c.prepare.settling_time, o.quiet);
    initial = prepare_sample(c, threads, [&](double t) { settle.update(t, std::llround(t / dt)); });
    settle.finish();
  }

  sim::Simulation sim(particles_from_snapshot(initial, c.material.density), tray_box(c), tray_planes(c),
                      tray_contacts(c), tray_settings(c, threads));
  std::vector<io::PvdEntry> pvd;
  write_snapshot(c, o.out_dir, sim.snapshot(), pvd);
  std::vector<std::int64_t> snapshot_steps;
  for (double t : times) snapshot_steps.push_back(std::llround(t / dt));
  snapshot_steps.erase(std::unique(snapshot_steps.begin(), snapshot_steps.end()), snapshot_steps.end());

  const auto total = static_cast<std::int64_t>(std::llround(c.run.duration / dt));
  const std::int64_t chunk = c.run.steps_per_chunk;
  std::size_t next_snapshot = 0;
  while (next_snapshot < snapshot_steps.size() && snapshot_steps[next_snapshot] <= 0) ++next_snapshot;
  sim::Progress progress("run", c.run.duration, o.quiet);
  RunResult result;
  const auto loop_start = std::chrono::steady_clock::now();
  std::size_t snapshots_written = 1;
  while (sim.step() < total) {
    // Chunk boundaries depend on step numbers only, never on timing: results stay
    // bit-identical whatever the machine, the thread count or the progress display.
    std::int64_t next = std::min(total, (sim.step() / chunk + 1) * chunk);
    if (next_snapshot < snapshot_steps.size()) next = std::min(next, snapshot_steps[next_snapshot]);
    if (sim.advance(next - sim.step()) != sim::Health::Ok) {
      result.ok = false;
      result.message = sim.health_message();
      break;
    }
    if (next_snapshot < snapshot_steps.size() && sim.step() == snapshot_steps[next_snapshot]) {
      write_snapshot(c, o.out_dir, sim.snapshot(), pvd);
      ++snapshots_written;
      ++next_snapshot;
    }
    progress.update(sim.time(), sim.step());
  }
  progress.finish();
  const auto end = std::chrono::steady_clock::now();
  result.steps = sim.step();
  result.simulated_time = sim.time();
  result.wall_time = std::chrono::duration<double>(end - wall_start).count();
  const double loop_time = std::chrono::duration<double>(end - loop_start).count();
  result.particle_steps_per_second =
      loop_time > 0.0 ? static_cast<double>(sim.step()) * static_cast<double>(sim.particles().size()) / loop_time : 0.0;

  io::Json summary = io::Json::object();
  summary["status"] = result.ok ? "completed" : "failed";
  if (!result.ok) summary["message"] = result.message;
  summary["steps"] = static_cast<double>(result.steps);
  summary["simulated_time"] = result.simulated_time;
  summary["wall_time"] = result.wall_time;
  summary["particles"] = static_cast<double>(sim.particles().size());
  summary["threads"] = threads;
  summary["particle_steps_per_second"] = result.particle_steps_per_second;
  const auto e = sim.energies();
  summary["energies"]["kinetic"] = e.kinetic;
  summary["energies"]["rotational"] = e.rotational;
  summary["energies"]["potential"] = e.potential;
  summary["largest_overlap"] = sim.overlaps().max_overlap;
  summary["largest_overlap_fraction"] = sim.overlaps().max_fraction;
  summary["collision_duration_estimate"] = tc;
  summary["collision_duration_over_timestep"] = tc / dt;
  summary["list_builds"] = static_cast<double>(sim.list_builds());
  summary["snapshots"] = static_cast<double>(snapshots_written);
  const auto& t = sim.timers();
  summary["phase_seconds"]["integration"] = t.integration;
  summary["phase_seconds"]["neighbor"] = t.neighbor;
  summary["phase_seconds"]["pair_contacts"] = t.pairs;
  summary["phase_seconds"]["wall_contacts"] = t.walls;
  summary["phase_seconds"]["run_loop_total"] = loop_time;
  io::write_text_atomic(o.out_dir / "summary.json", summary.dump());
  if (result.ok) {
    log.line(format("done: %g steps, %.4g s simulated in %.4g s wall", static_cast<double>(result.steps),
                    result.simulated_time, result.wall_time) +
             format(", %.3g particle-steps/s", result.particle_steps_per_second));
  } else {
    log.line("stopped: " + result.message + " (the last good snapshot is kept)");
  }
  return result;
}

}  // namespace shakebox::scenario
