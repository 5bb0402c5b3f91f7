// A run directory as `shakebox run` writes it: run.json (box, periodic axes, time step,
// tray motion x(t) = A sin(omega t + phi), snapshot interval) and snapshots/snapshot_N.h5.
// Snapshots the thesis uses are taken at every second turning point (3.5.3), i.e. at one
// tray phase; selecting that phase keeps maps and stripe tracking stroboscopic.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "shakebox/core/box.hpp"
#include "shakebox/sim/step_clock.hpp"

namespace shakebox::analysis {

struct RunInfo {
  std::filesystem::path dir;
  std::size_t particles = 0;
  core::Box box;
  double timestep = 0.0;           // [s], the smallest where it changes along the run
  std::vector<sim::ClockPiece> timesteps;  // run.json's "timesteps"; empty in older runs
  double duration = 0.0;           // [s]
  double amplitude = 0.0;          // [m]
  double angular_frequency = 0.0;  // omega [rad/s]
  double phase = 0.0;              // phi [rad]
  double snapshot_interval = 0.0;  // [s], 0 if not given

  // The time of a step [s], through the stretches of the run's steps where it has them.
  [[nodiscard]] double time_of(std::int64_t step) const noexcept;
  // T = 2 pi / omega [s]; 0 for an unshaken tray.
  [[nodiscard]] double period() const noexcept;
  // omega t + phi wrapped into [0, 2 pi) [rad].
  [[nodiscard]] double tray_phase(double time) const noexcept;
};

// Throws core::InputError naming run.json when it is missing or lacks a key the analysis needs.
[[nodiscard]] RunInfo read_run_info(const std::filesystem::path& run_dir);

struct SnapshotFile {
  std::filesystem::path path;
  std::int64_t step = 0;
};

// snapshots/snapshot_<step>.h5 sorted by step (so 9-digit steps sort after 8-digit ones);
// temporaries of a run in progress (snapshot_N.h5.tmpPID) are not listed.
[[nodiscard]] std::vector<SnapshotFile> list_snapshots(const std::filesystem::path& run_dir);

struct PhaseSelection {
  std::vector<std::size_t> frames;  // indices into the times given, ascending
  double phase = 0.0;               // [rad] the tray phase they share
  bool stroboscopic = false;        // false: no common phase, every frame was kept
};

// The frames at the tray phase most snapshots share (within 0.1 rad).
[[nodiscard]] PhaseSelection select_stroboscopic(std::span<const double> time, const RunInfo& run);

}  // namespace shakebox::analysis
