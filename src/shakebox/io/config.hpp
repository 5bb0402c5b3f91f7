// The configuration of a run, read from TOML (toml++) with --set overrides. Every key
// is documented in docs/config.md; defaults are the thesis' tables 3.3 and 3.4. Unknown
// keys, wrong types and impossible values are refused with the key and the file's line.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "shakebox/contact/law_choice.hpp"
#include "shakebox/contact/material.hpp"
#include "shakebox/integrate/scheme.hpp"

namespace shakebox::io {

// How the sample's radii are drawn (docs/config.md): uniform in [radius_min, radius_max]
// (table 3.2), normal truncated to that range, or resampled from measured radii.
enum class RadiusDistribution { Uniform, Normal, Empirical };

struct SystemConfig {
  int particles = 4000;
  std::array<double, 3> box{0.4, 0.02, 0.1};  // [m]
  std::array<bool, 3> periodic{true, false, false};
  double radius_min = 0.00025;  // [m]
  double radius_max = 0.0005;   // [m]
  std::uint64_t seed = 1;
  std::string initial_state;    // H5MD file from `shakebox prepare`; empty: prepare here
  bool side_walls = true;       // walls at y = 0 and y = ly unless y is periodic
  RadiusDistribution radius_distribution = RadiusDistribution::Uniform;
  double radius_mean = 0.0;     // [m] normal: mean before truncation
  double radius_std = 0.0;      // [m] normal: standard deviation before truncation
  std::vector<double> radius_values;  // [m] empirical: drawn from uniformly, with replacement
};

// A sphere given explicitly ([[particle]] tables): single-particle and collision studies.
struct ExplicitParticle {
  std::array<double, 3> position{};          // [m]
  std::array<double, 3> velocity{};          // [m/s]
  std::array<double, 3> angular_velocity{};  // [rad/s]
  double radius = 0.0;                       // [m]
};

// One stretch of a shaking schedule ([[shaking.segment]]): A sin(omega t + phase) with the
// phase carried over from the segment before, reached over `ramp` seconds.
struct ShakingSegment {
  double amplitude = 0.0;          // A [m]
  double angular_frequency = 0.0;  // omega [rad/s]
  double duration = 0.0;           // [s]; the last segment lasts until run.duration
  double ramp = 0.0;               // [s] amplitude and frequency blended smoothly from the previous segment's
  double snapshot_interval = 0.0;  // [s]; > 0: snapshots at this interval instead of turning points
};

struct ShakingConfig {
  double amplitude = 0.025;         // A [m]
  double angular_frequency = 20.0;  // omega [rad/s] (the thesis' "nu = 20 1/s")
  double phase = 0.0;               // [rad], x = A sin(omega t + phase)
  // Empty: one segment of the keys above for the whole run. Given, amplitude and
  // angular_frequency are the last segment's (the one the run ends in).
  std::vector<ShakingSegment> segments;
};

struct RunConfig {
  double duration = 20.0;   // [s]
  double timestep = 8e-6;   // [s]
  // run.timestep = "auto": 1/16 of the collision duration of eq. 3.19 (io/collision_time.hpp),
  // timestep then the smallest; under a schedule each stretch of the shaking takes its own
  // (scenario/tray_motion.hpp, run_clock).
  bool timestep_auto = false;
  double gravity = -10.0;   // z component [m/s^2]
  integrate::Scheme integrator = integrate::Scheme::VelocityVerlet;
  bool confine_to_floor = false;
  double max_overlap_fraction = 0.2;
  int threads = 0;          // 0: all cores
  int steps_per_chunk = 2000;
};

struct StudyConfig {
  bool particle_friction = true;
  bool particle_dissipation = true;
  bool rolling_friction = true;
};

struct OutputConfig {
  int snapshot_turning_points = 2;  // a snapshot at every n-th turning point of the tray
  double snapshot_interval = 0.0;   // [s]; > 0 replaces the turning-point schedule
  bool h5md = true;
  bool vtk = false;
  // The camera's compact record (scenario/tray/camera_output.hpp): every snapshot time
  // becomes a camera frame; full snapshots only at the start, the end and the first
  // snapshot time of each full_snapshot_interval.
  bool camera = false;
  int camera_batch = 200;               // frames per camera/frames_*.h5 file
  double full_snapshot_interval = 0.0;  // [s]; 0: start and end only
};

// Where the sample's spheres start: on a lattice (thesis 3.5.3) or at random over the
// floor, one layer, without overlap (random sequential addition).
enum class Placement { Lattice, Random };

struct PrepareConfig {
  Placement placement = Placement::Lattice;
  int layers = 1;
  double velocity_min = -0.005;  // [m/s]
  double velocity_max = 0.005;   // [m/s]
  double settling_time = 10.0;   // [s]
  double lattice_gap = 0.05;     // spacing = 2 r_max (1 + gap)
};

struct NeighborConfig {
  double skin = 2.5e-4;  // [m]
  int sort_every = 20;
};

struct Config {
  SystemConfig system;
  contact::Material material;
  contact::Material walls;
  contact::LawSelection contact;
  ShakingConfig shaking;
  RunConfig run;
  StudyConfig study;
  OutputConfig output;
  PrepareConfig prepare;
  NeighborConfig neighbor;
  std::vector<ExplicitParticle> particle;  // when given, replaces sample preparation
  std::filesystem::path source;
};

// Reads a config file and applies `key=value` overrides (values in TOML syntax; a bare
// word is taken as a string). Throws core::InputError naming the key and line.
[[nodiscard]] Config load_config(const std::filesystem::path& file,
                                 const std::vector<std::string>& overrides = {});
// The same from TOML text (tests, and configs that come from elsewhere).
[[nodiscard]] Config parse_config(const std::string& toml_text, const std::string& source_name,
                                  const std::vector<std::string>& overrides = {});
// A TOML basic string holding s: quotes and backslashes escaped (overrides, resolved files).
[[nodiscard]] std::string toml_quote(const std::string& s);
// Every setting as it is used, as TOML that load_config reads back to the same Config.
[[nodiscard]] std::string resolved_toml(const Config& config);

}  // namespace shakebox::io
