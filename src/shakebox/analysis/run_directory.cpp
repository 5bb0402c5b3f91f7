// Reading run.json and listing the snapshots of a run directory; choosing the snapshots
// taken at one tray phase (thesis 3.5.3: every second turning point).
#include "shakebox/analysis/run_directory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>
#include <system_error>

#include "shakebox/core/input_error.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/json.hpp"

namespace shakebox::analysis {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double number(const io::Json& object, std::string_view key, const std::filesystem::path& file, bool required,
              double fallback = 0.0) {
  const io::Json* v = object.find(key);
  if (v == nullptr || !v->is_number()) {
    if (required) throw core::InputError(file.string() + ": missing number \"" + std::string(key) + "\"");
    return fallback;
  }
  return v->as_number();
}

double circular_distance(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), kTwoPi);
  return std::min(d, kTwoPi - d);
}

}  // namespace

double RunInfo::period() const noexcept { return angular_frequency > 0.0 ? kTwoPi / angular_frequency : 0.0; }

double RunInfo::tray_phase(double time) const noexcept {
  double p = std::fmod(angular_frequency * time + phase, kTwoPi);
  if (p < 0.0) p += kTwoPi;
  return p;
}

double RunInfo::time_of(std::int64_t step) const noexcept {
  return timesteps.empty() ? static_cast<double>(step) * timestep : sim::time_of(timesteps, step);
}

RunInfo read_run_info(const std::filesystem::path& run_dir) {
  const auto file = run_dir / "run.json";
  std::error_code ec;
  if (!std::filesystem::is_directory(run_dir, ec)) throw core::InputError(run_dir.string() + ": not a run directory");
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw core::InputError(file.string() + ": missing (not a directory written by `shakebox run`?)");
  }
  io::Json json;
  try {
    json = io::Json::parse(io::read_text(file));
  } catch (const std::exception& e) {
    throw core::InputError(file.string() + ": " + e.what());
  }
  if (!json.is_object()) throw core::InputError(file.string() + ": not a JSON object");
  RunInfo run;
  run.dir = run_dir;
  run.particles = static_cast<std::size_t>(number(json, "particles", file, false));
  const io::Json* box = json.find("box");
  if (box == nullptr || !box->is_array() || box->as_array().size() != 3) {
    throw core::InputError(file.string() + ": \"box\" must be [lx, ly, lz] in metres");
  }
  for (int a = 0; a < 3; ++a) {
    const auto& l = box->as_array()[static_cast<std::size_t>(a)];
    if (!l.is_number() || !(l.as_number() > 0.0)) throw core::InputError(file.string() + ": box lengths must be positive");
    run.box.length[static_cast<std::size_t>(a)] = l.as_number();
  }
  run.box.periodic = {false, false, false};
  if (const io::Json* periodic = json.find("periodic"); periodic != nullptr && periodic->is_array()) {
    for (const auto& axis : periodic->as_array()) {
      if (!axis.is_string()) continue;
      if (axis.as_string() == "x") run.box.periodic[0] = true;
      if (axis.as_string() == "y") run.box.periodic[1] = true;
      if (axis.as_string() == "z") run.box.periodic[2] = true;
    }
  }
  run.timestep = number(json, "timestep", file, false);
  if (const io::Json* pieces = json.find("timesteps"); pieces != nullptr && pieces->is_array()) {
    for (const auto& e : pieces->as_array()) {
      if (!e.is_object()) throw core::InputError(file.string() + ": \"timesteps\" must hold objects");
      sim::ClockPiece p;
      p.first_step = static_cast<std::int64_t>(number(e, "first_step", file, false));
      p.start_time = number(e, "start_time_s", file, false);
      p.timestep = number(e, "timestep_s", file, false);
      if (!(p.timestep > 0.0)) throw core::InputError(file.string() + ": \"timesteps\": timestep_s must be positive");
      run.timesteps.push_back(p);
    }
  }
  run.duration = number(json, "duration", file, false);
  run.snapshot_interval = number(json, "snapshot_interval", file, false);
  const io::Json* shaking = json.find("shaking");
  if (shaking == nullptr || !shaking->is_object()) throw core::InputError(file.string() + ": missing \"shaking\"");
  run.amplitude = number(*shaking, "amplitude", file, true);
  run.angular_frequency = number(*shaking, "angular_frequency", file, true);
  run.phase = number(*shaking, "phase", file, false);
  return run;
}

std::vector<SnapshotFile> list_snapshots(const std::filesystem::path& run_dir) {
  std::vector<SnapshotFile> files;
  const auto dir = run_dir / "snapshots";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    constexpr std::string_view prefix = "snapshot_", suffix = ".h5";
    if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) continue;
    const std::string_view digits(name.data() + prefix.size(), name.size() - prefix.size() - suffix.size());
    SnapshotFile f{entry.path(), 0};
    const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), f.step);
    if (err != std::errc{} || end != digits.data() + digits.size()) continue;
    files.push_back(std::move(f));
  }
  std::sort(files.begin(), files.end(), [](const SnapshotFile& a, const SnapshotFile& b) {
    return a.step != b.step ? a.step < b.step : a.path < b.path;
  });
  return files;
}

PhaseSelection select_stroboscopic(std::span<const double> time, const RunInfo& run) {
  PhaseSelection s;
  const std::size_t n = time.size();
  const auto keep_all = [&] {
    s.frames.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.frames[i] = i;
    s.stroboscopic = false;
    return s;
  };
  if (n == 0 || !(run.angular_frequency > 0.0)) return keep_all();
  // Histogram of phases in 5-degree bins, shifted by half a bin so that turning points
  // (multiples of pi/2) sit in the middle of one; each bin counts with its neighbours, so
  // a cluster split by a bin edge still wins. Ties go to the phase of the latest snapshot
  // (the one a run in progress keeps writing).
  constexpr int kBins = 72;
  std::vector<int> counts(kBins, 0);
  const auto bin = [&](double p) { return static_cast<int>(std::floor(p / kTwoPi * kBins + 0.5)) % kBins; };
  for (double t : time) ++counts[static_cast<std::size_t>(bin(run.tray_phase(t)))];
  const auto around = [&](int b) {
    return counts[static_cast<std::size_t>((b + kBins - 1) % kBins)] + counts[static_cast<std::size_t>(b)] +
           counts[static_cast<std::size_t>((b + 1) % kBins)];
  };
  int best = bin(run.tray_phase(time[n - 1]));
  for (int b = 0; b < kBins; ++b) {
    if (around(b) > around(best)) best = b;
  }
  // Circular mean of the phases in that bin and its neighbours, then everything near it.
  double sx = 0.0, sy = 0.0;
  for (double t : time) {
    const double p = run.tray_phase(t);
    if (std::abs(bin(p) - best) <= 1 || std::abs(bin(p) - best) == kBins - 1) {
      sx += std::cos(p);
      sy += std::sin(p);
    }
  }
  double centre = std::atan2(sy, sx);
  if (centre < 0.0) centre += kTwoPi;
  for (std::size_t i = 0; i < n; ++i) {
    if (circular_distance(run.tray_phase(time[i]), centre) <= 0.1) s.frames.push_back(i);
  }
  // Without a phase a third of the snapshots share (free snapshot intervals), keep them all;
  // a third leaves room for both turning points plus an initial frame.
  if (n > 2 && 3 * s.frames.size() < n) return keep_all();
  s.phase = centre;
  s.stroboscopic = true;
  return s;
}

}  // namespace shakebox::analysis
