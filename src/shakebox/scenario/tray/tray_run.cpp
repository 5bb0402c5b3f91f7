#include "shakebox/scenario/tray/tray_run.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>


#include "shakebox/core/input_error.hpp"
#include "shakebox/core/signal_guard.hpp"
#include "shakebox/core/snapshot.hpp"
#include "shakebox/core/version.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/checkpoint.hpp"
#include "shakebox/io/collision_time.hpp"
#include "shakebox/io/h5md.hpp"
#include "shakebox/io/json.hpp"
#include "shakebox/io/limits.hpp"
#include "shakebox/io/stale_temporaries.hpp"
#include "shakebox/io/state_check.hpp"
#include "shakebox/io/vtk.hpp"
#include "shakebox/scenario/engine_setup.hpp"
#include "shakebox/scenario/tray/camera_output.hpp"
#include "shakebox/scenario/tray/sample_preparation.hpp"
#include "shakebox/scenario/tray_motion.hpp"
#include "shakebox/sim/progress.hpp"
#include "shakebox/sim/simulation.hpp"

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
  // Why a run stopped reaches stderr even when quiet: a silent stop reads as success.
  void always(const std::string& s) {
    out_ << s << '\n';
    out_.flush();
    std::fprintf(stderr, "%s\n", s.c_str());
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
  // The steps of the shaking's stretches (one entry for one step throughout): a frame's
  // time is start_time_s + (step - first_step) timestep_s of the last entry not after it.
  io::Json pieces = io::Json::array();
  const sim::StepClock clock = run_clock(c);
  for (const auto& piece : clock.pieces()) {
    io::Json e = io::Json::object();
    e["first_step"] = static_cast<double>(piece.first_step);
    e["start_time_s"] = piece.start_time;
    e["timestep_s"] = piece.timestep;
    pieces.push_back(e);
  }
  j["timesteps"] = pieces;
  j["duration"] = c.run.duration;
  j["shaking"]["amplitude"] = c.shaking.amplitude;
  j["shaking"]["angular_frequency"] = c.shaking.angular_frequency;
  j["shaking"]["phase"] = c.shaking.phase;
  if (const auto schedule = tray_schedule(c)) {
    // The analysis reads one sinusoid: the last segment's, the one the run ends in.
    j["shaking"]["phase"] = schedule->stages().back().phase;
    io::Json segments = io::Json::array();
    for (const auto& g : schedule->stages()) {
      io::Json e = io::Json::object();
      e["begin_s"] = g.begin;
      e["ramp_end_s"] = g.ramp_end;
      e["end_s"] = g.end;
      e["amplitude"] = g.amplitude;
      e["angular_frequency"] = g.angular_frequency;
      e["phase"] = g.phase;
      e["snapshot_interval"] = g.snapshot_interval;
      segments.push_back(e);
    }
    j["shaking"]["segments"] = segments;
  }
  j["snapshot_interval"] = snapshot_interval;
  j["snapshot_turning_points"] = c.output.snapshot_turning_points;
  j["seed"] = static_cast<double>(c.system.seed);
  j["shakebox_version"] = core::version();
  j["git_commit"] = core::git_commit();
  return j;
}

void write_snapshot(const io::Config& c, const fs::path& out, const core::Snapshot& s,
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

// What the loop carries between a run's start, its checkpoints and its resumption.
struct Session {
  Session(const io::Config& c, const RunOptions& o, RunLog& l, std::vector<io::PvdEntry> p, std::int64_t written,
          double before)
      : config(c), options(o), log(l), pvd(std::move(p)), snapshots_written(written), wall_before(before),
        camera(o.out_dir, c.output.camera_batch) {}
  const io::Config& config;
  const RunOptions& options;
  RunLog& log;
  std::vector<io::PvdEntry> pvd;
  std::int64_t snapshots_written = 0;
  double wall_before = 0.0;  // [s] spent in earlier parts of the run
  CameraRecorder camera;
};

// A frame at a snapshot time: in full, or with output.camera as a camera frame, in full
// too when `full` (the run's first and last, and one each full_snapshot_interval).
void record_frame(Session& s, const core::Snapshot& frame, bool full) {
  if (s.config.output.camera) s.camera.record(frame);
  if (!s.config.output.camera || full) {
    write_snapshot(s.config, s.options.out_dir, frame, s.pvd);
    ++s.snapshots_written;
  }
}

void write_checkpoint(Session& s, const sim::Simulation& sim, double wall_time) {
  s.camera.flush();
  io::Checkpoint cp;
  cp.state = sim.state();
  cp.resolved_config = io::resolved_toml(s.config);
  cp.vtk_files = s.pvd;
  cp.snapshots_written = s.snapshots_written;
  cp.wall_time = wall_time;
  io::write_checkpoint(s.options.out_dir / "checkpoint.bin", cp);
}

RunResult run_loop(Session& session, sim::Simulation& sim, std::chrono::steady_clock::time_point wall_start);

// The files a run writes into its directory: a directory holding any of them holds a run.
constexpr const char* kRunEntries[] = {"config.resolved.toml", "run.json", "run.log", "summary.json",
                                       "checkpoint.bin", "snapshots", "camera", "vtk", "analysis"};

// A run never mixes with an earlier one in the same directory: refused unless overwrite,
// which removes the earlier run's files (and only those).
void claim_run_directory(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  std::vector<fs::path> found;
  for (const char* e : kRunEntries) {
    if (fs::exists(dir / e, ec)) found.push_back(dir / e);
  }
  if (found.empty()) return;
  if (!overwrite) {
    throw core::InputError("--out " + dir.string() + ": holds a previous run (" + found.front().filename().string() +
                           "); give --overwrite to replace it, `shakebox run --resume " + dir.string() +
                           "` to continue it, or another --out");
  }
  for (const auto& f : found) fs::remove_all(f);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

RunResult start_run(const io::Config& c, const RunOptions& o, RunLog& log, int threads, const core::Snapshot& initial,
                    std::chrono::steady_clock::time_point wall_start, double wall_before) {
  sim::Simulation sim = make_simulation(engine_setup(c, threads), particles_from_snapshot(initial, c.material.density));
  Session session(c, o, log, {}, 0, wall_before);
  record_frame(session, sim.snapshot(), true);
  return run_loop(session, sim, wall_start);
}

// Settles the sample (thesis 3.5.3), from the lattice or from a preparation checkpoint,
// then runs. A signal during settling writes a checkpoint of the settling itself.
RunResult prepare_and_run(const io::Config& c, const RunOptions& o, RunLog& log, int threads,
                          const sim::SimulationState* resume_from, std::chrono::steady_clock::time_point wall_start,
                          double wall_before) {
  const double dt = c.run.timestep;
  core::Snapshot initial;
  {
    sim::Progress settle("settling", c.prepare.settling_time, o.quiet);
    try {
      initial = prepare_sample(c, threads, [&](double t) { settle.update(t, std::llround(t / dt)); }, resume_from);
    } catch (PreparationStopped& stop) {
      settle.finish();
      const double settled = static_cast<double>(stop.state.step) * dt;
      io::Checkpoint cp;
      cp.state = std::move(stop.state);
      cp.resolved_config = io::resolved_toml(c);
      cp.preparing = true;
      cp.wall_time = wall_before + seconds_since(wall_start);
      io::write_checkpoint(o.out_dir / "checkpoint.bin", cp);
      RunResult r;
      r.interrupted = true;
      r.wall_time = cp.wall_time;
      r.message = std::string(core::signal_name(stop.signal)) + " during sample preparation" +
                  format(" (%.4g of %.4g s settled)", settled, c.prepare.settling_time) +
                  ": checkpoint written; continue with `shakebox run --resume " + o.out_dir.string() + "`";
      io::Json summary = io::Json::object();
      summary["status"] = "interrupted";
      summary["message"] = r.message;
      summary["phase"] = "preparation";
      io::write_text_atomic(o.out_dir / "summary.json", summary.dump());
      log.always("stopped by " + r.message);
      return r;
    }
    settle.finish();
  }
  return start_run(c, o, log, threads, initial, wall_start, wall_before);
}

}  // namespace

RunResult run_tray(const io::Config& c, const RunOptions& o) {
  // From the first step of preparation to the last byte written.
  const core::StopSignalGuard signals;
  const auto wall_start = std::chrono::steady_clock::now();
  const int threads = resolve_threads(o.threads, c);
  if (o.out_dir.empty()) throw core::InputError("--out: give a run directory");
  // Everything that can be refused is checked before the run directory is touched.
  const std::optional<GivenState> given = given_initial_state(c);
  if (!given) (void)initial_sample(c);  // refuses a sample that does not fit
  claim_run_directory(o.out_dir, o.overwrite);
  io::remove_stale_temporaries(o.out_dir);
  fs::create_directories(o.out_dir / "snapshots");
  RunLog log(o.out_dir / "run.log", o.quiet);
  io::write_text_atomic(o.out_dir / "config.resolved.toml", io::resolved_toml(c));

  const double dt = c.run.timestep;
  const auto times = tray_snapshot_times(c);
  const double interval = times.size() > 1 ? times[1] - times[0] : c.run.duration;
  io::write_text_atomic(o.out_dir / "run.json", run_description(c, interval).dump());

  const double tc = shortest_collision_duration(c);
  log.line(format("shakebox: %g particles, dt = %g s, %g threads", c.system.particles, dt, threads));
  log.line(format("collision duration (eq. 3.19, smallest pair at the largest expected speed): %.3g s = %.1f dt",
                  tc, tc / dt));
  if (c.run.timestep_auto) {
    log.line(format("run.timestep = \"auto\": dt = %.4g s, 1/%g of that duration", dt, io::kAutoStepsPerCollision));
    const sim::StepClock clock = run_clock(c);
    if (clock.pieces().size() > 1) {
      for (const auto& piece : clock.pieces()) {
        log.line(format("  the shaking's stretch from t = %.6g s (step %.0f): dt = %.4g s", piece.start_time,
                        static_cast<double>(piece.first_step), piece.timestep));
      }
    }
  }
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

  if (given) {
    log.line(given->note);
    return start_run(c, o, log, threads, given->snapshot, wall_start, 0.0);
  }
  log.line(format("preparing the sample (thesis 3.5.3): seed %g, settling %g s", static_cast<double>(c.system.seed),
                  c.prepare.settling_time));
  return prepare_and_run(c, o, log, threads, nullptr, wall_start, 0.0);
}

RunResult resume_tray(const RunOptions& o) {
  const core::StopSignalGuard signals;
  const auto wall_start = std::chrono::steady_clock::now();
  const fs::path config_file = o.out_dir / "config.resolved.toml";
  const fs::path checkpoint_file = o.out_dir / "checkpoint.bin";
  std::error_code ec;
  if (!fs::exists(checkpoint_file, ec)) {
    throw core::InputError(checkpoint_file.string() + ": no checkpoint to resume from");
  }
  const io::Config c = io::load_config(config_file);
  io::Checkpoint cp;
  try {
    cp = io::read_checkpoint(checkpoint_file);
  } catch (const io::SnapshotError& e) {
    throw core::InputError(e.what());
  }
  if (cp.resolved_config != io::resolved_toml(c)) {
    throw core::InputError(config_file.string() + ": differs from the configuration the checkpoint was written with");
  }
  const int threads = resolve_threads(o.threads, c);
  EngineSetup engine = engine_setup(c, threads);
  // The step the saved state was taking: that of the stretch its own clock started in.
  if (!cp.preparing) engine.settings.timestep = run_clock(c).piece_at(cp.state.start_step).timestep;
  if (std::string e = io::state_problem(cp.state, engine.contacts.particle_materials.size()); !e.empty()) {
    throw core::InputError(checkpoint_file.string() + ": damaged checkpoint: " + e);
  }
  if (std::string e = sim::history_mismatch(cp.state, engine.contacts); !e.empty()) {
    throw core::InputError(checkpoint_file.string() + ": cannot resume: " + e);
  }
  if (cp.state.particles.size() != static_cast<std::size_t>(c.system.particles)) {
    throw core::InputError(checkpoint_file.string() + ": damaged checkpoint: it holds " +
                           std::to_string(cp.state.particles.size()) + " particles, the run has " +
                           std::to_string(c.system.particles));
  }
  io::remove_stale_temporaries(o.out_dir);
  RunLog log(o.out_dir / "run.log", o.quiet);
  if (cp.preparing) {
    log.line(format("resuming the sample preparation at t = %.6g s of %.6g s with %g threads",
                    static_cast<double>(cp.state.step) * c.run.timestep, c.prepare.settling_time, threads));
    try {
      return prepare_and_run(c, o, log, threads, &cp.state, wall_start, cp.wall_time);
    } catch (const std::invalid_argument& e) {
      throw core::InputError(checkpoint_file.string() + ": damaged checkpoint: " + e.what());
    }
  }
  sim::Simulation sim = [&] {
    try {
      return make_simulation(engine, std::move(cp.state));
    } catch (const std::invalid_argument& e) {
      throw core::InputError(checkpoint_file.string() + ": damaged checkpoint: " + e.what());
    }
  }();
  log.line(format("resuming at t = %.6g s (step %g) with %g threads", sim.time(), static_cast<double>(sim.step()),
                  threads));
  CameraRecorder::discard_after(o.out_dir, sim.step());
  Session session(c, o, log, std::move(cp.vtk_files), cp.snapshots_written, cp.wall_time);
  return run_loop(session, sim, wall_start);
}

namespace {

// Whether snapshot k of the run (of steps) is written in full beside the camera's frame.
bool full_snapshot(const std::vector<std::int64_t>& steps, std::size_t k, const sim::StepClock& clock,
                   const io::OutputConfig& o) {
  if (k + 1 == steps.size()) return true;
  const double every = o.full_snapshot_interval;
  if (!(every > 0.0)) return false;
  const double before = k == 0 ? 0.0 : clock.time_at(steps[k - 1]);
  return std::floor(clock.time_at(steps[k]) / every) > std::floor(before / every);
}

RunResult run_loop(Session& session, sim::Simulation& sim, std::chrono::steady_clock::time_point wall_start) {
  const io::Config& c = session.config;
  const RunOptions& o = session.options;
  RunLog& log = session.log;
  const sim::StepClock clock = run_clock(c);
  const double tc = shortest_collision_duration(c);
  const int threads = sim.settings().threads;
  const auto times = tray_snapshot_times(c);
  std::vector<std::int64_t> snapshot_steps;
  for (double t : times) snapshot_steps.push_back(clock.step_at(t));
  snapshot_steps.erase(std::unique(snapshot_steps.begin(), snapshot_steps.end()), snapshot_steps.end());
  auto last_checkpoint = std::chrono::steady_clock::now();
  const std::int64_t total = clock.step_at(c.run.duration);
  const std::int64_t chunk = c.run.steps_per_chunk;
  std::size_t next_snapshot = 0;
  while (next_snapshot < snapshot_steps.size() && snapshot_steps[next_snapshot] <= sim.step()) ++next_snapshot;
  sim::Progress progress("run", c.run.duration, o.quiet);
  RunResult result;
  const auto loop_start = std::chrono::steady_clock::now();
  const std::int64_t first_step = sim.step();
  while (sim.step() < total) {
    // Chunk boundaries depend on step numbers only, never on timing: results stay
    // bit-identical whatever the machine, the thread count or the progress display.
    std::int64_t next = std::min({total, (sim.step() / chunk + 1) * chunk, clock.next_change_after(sim.step())});
    if (next_snapshot < snapshot_steps.size()) next = std::min(next, snapshot_steps[next_snapshot]);
    sim.change_timestep(clock.piece_at(sim.step()).timestep);
    if (sim.advance(next - sim.step()) != sim::Health::Ok) {
      result.ok = false;
      result.message = sim.health_message();
      break;
    }
    if (next_snapshot < snapshot_steps.size() && sim.step() == snapshot_steps[next_snapshot]) {
      record_frame(session, sim.snapshot(), full_snapshot(snapshot_steps, next_snapshot, clock, c.output));
      ++next_snapshot;
    }
    progress.update(sim.time(), sim.step() - first_step);
    // Checkpoints never change the state: results are the same with or without them.
    const auto now = std::chrono::steady_clock::now();
    const bool due = o.checkpoint_every > 0.0 &&
                     std::chrono::duration<double>(now - last_checkpoint).count() >= o.checkpoint_every;
    const int stop = core::stop_signal();
    if (due || stop != 0) {
      write_checkpoint(session, sim, session.wall_before + std::chrono::duration<double>(now - wall_start).count());
      last_checkpoint = now;
      if (stop != 0) {
        result.interrupted = true;
        result.message = std::string(core::signal_name(stop)) +
                         ": checkpoint written; continue with `shakebox run --resume " + o.out_dir.string() + "`";
        break;
      }
    }
  }
  progress.finish();
  session.camera.flush();
  const auto end = std::chrono::steady_clock::now();
  result.steps = sim.step();
  result.simulated_time = sim.time();
  result.wall_time = session.wall_before + std::chrono::duration<double>(end - wall_start).count();
  const double loop_time = std::chrono::duration<double>(end - loop_start).count();
  result.particle_steps_per_second =
      loop_time > 0.0 ? static_cast<double>(sim.step() - first_step) * static_cast<double>(sim.particles().size()) / loop_time
                      : 0.0;

  io::Json summary = io::Json::object();
  summary["status"] = !result.ok ? "failed" : result.interrupted ? "interrupted" : "completed";
  if (!result.message.empty()) summary["message"] = result.message;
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
  // The shortest collision over the run's smallest step, the one it was resolved with.
  summary["collision_duration_over_timestep"] = tc / c.run.timestep;
  summary["list_builds"] = static_cast<double>(sim.list_builds());
  summary["snapshots"] = static_cast<double>(session.snapshots_written);
  if (c.output.camera) summary["camera_frames"] = static_cast<double>(next_snapshot + 1);
  const auto& t = sim.timers();
  summary["phase_seconds"]["integration"] = t.integration;
  summary["phase_seconds"]["neighbor"] = t.neighbor;
  summary["phase_seconds"]["pair_contacts"] = t.pairs;
  summary["phase_seconds"]["wall_contacts"] = t.walls;
  summary["phase_seconds"]["run_loop_total"] = loop_time;
  // A resumed run's wall time, steps and phases count every part; its rate and loop time
  // only this one (a part can share the machine with other work; rates compare per part).
  summary["part"]["first_step"] = static_cast<double>(first_step);
  summary["part"]["steps"] = static_cast<double>(sim.step() - first_step);
  summary["part"]["loop_seconds"] = loop_time;
  io::write_text_atomic(o.out_dir / "summary.json", summary.dump());
  if (result.interrupted) {
    log.always("stopped by " + result.message);
  } else if (result.ok) {
    const std::string rate = format("%.3g particle-steps/s", result.particle_steps_per_second);
    log.line(format("done: %g steps, %.4g s simulated in %.4g s wall", static_cast<double>(result.steps),
                    result.simulated_time, result.wall_time) +
             (first_step == 0 ? ", " + rate
                              : format(" (all parts); this part: %g steps at ", static_cast<double>(sim.step() - first_step)) +
                                    rate));
  } else {
    log.always("stopped: " + result.message + " (the last good snapshot is kept)");
  }
  return result;
}

}  // namespace

}  // namespace shakebox::scenario
