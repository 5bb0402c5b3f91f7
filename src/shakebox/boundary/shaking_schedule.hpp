// A shaking schedule: segments of x = A_k sin(omega_k t + phi_k) one after the other (the
// experiment of thesis 2.2.5: fluidised at 5 Hz and 2 cm, then 3 Hz and 1 cm). The phase is
// carried over so that the tray's position is continuous at every change:
// - without a ramp, phi_k is chosen so that A_k sin(omega_k T + phi_k) is the position the
//   previous segment reached at the change T, on the branch whose velocity has the same
//   sign; the velocity's magnitude jumps (from A_{k-1} omega_{k-1} |cos| to A_k omega_k |cos|);
// - with a ramp of tau seconds, amplitude and frequency are blended over [T, T + tau] by
//   s(u) = 3u^2 - 2u^3 (u = (t - T) / tau): A(t) = A0 + (A_k - A0) s, theta'(t) = omega0 +
//   (omega_k - omega0) s, x = A sin theta. Since s'(0) = s'(1) = 0, A' vanishes at both ends
//   and theta' equals the old and the new frequency there, so the velocity A' sin theta +
//   A theta' cos theta is continuous as well as the position; phi_k = theta(T + tau) -
//   omega_k (T + tau). The first segment ramps up from rest (A0 = 0) when it has a ramp.
// Built once; evaluated once per step and plane (never per particle).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace shakebox::boundary {

struct ScheduleSegment {
  double amplitude = 0.0;          // A [m]
  double angular_frequency = 0.0;  // omega [rad/s]
  double duration = 0.0;           // [s]; <= 0 for the last: until the end of the run
  double ramp = 0.0;               // [s]
  double snapshot_interval = 0.0;  // [s]; > 0: snapshots at this interval in this segment
};

// A schedule that cannot be run: which segment (0-based) and key, and why.
class ScheduleError : public std::invalid_argument {
 public:
  ScheduleError(std::size_t segment, std::string key, const std::string& what)
      : std::invalid_argument(what), segment_(segment), key_(std::move(key)) {}
  [[nodiscard]] std::size_t segment() const noexcept { return segment_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }

 private:
  std::size_t segment_;
  std::string key_;
};

class ShakingSchedule {
 public:
  struct Stage {
    double begin = 0.0, ramp_end = 0.0, end = 0.0;   // [s]
    double amplitude = 0.0, angular_frequency = 0.0, phase = 0.0;  // after the ramp
    double from_amplitude = 0.0, from_frequency = 0.0, theta_begin = 0.0;  // the ramp's start
    double snapshot_interval = 0.0;
  };

  ShakingSchedule() = default;
  // phase: phi of the first segment at t = 0; duration: the run's, where the last ends.
  // Throws ScheduleError for a schedule that does not fit the run or cannot be continuous.
  ShakingSchedule(const std::vector<ScheduleSegment>& segments, double phase, double duration);

  [[nodiscard]] double displacement(double t) const noexcept { return evaluate(t, 0); }
  [[nodiscard]] double velocity(double t) const noexcept { return evaluate(t, 1); }
  [[nodiscard]] double acceleration(double t) const noexcept { return evaluate(t, 2); }
  // theta(t) of x = A(t) sin theta(t), continuous within a segment.
  [[nodiscard]] double phase_angle(double t) const noexcept;

  [[nodiscard]] const std::vector<Stage>& stages() const noexcept { return stages_; }
  [[nodiscard]] const Stage& stage_at(double t) const noexcept;
  // The largest tray speed anywhere in the schedule, bounded from above [m/s].
  [[nodiscard]] double peak_speed() const noexcept;
  // The same bound over a stage's ramp (from begin to ramp_end), and after it: A omega [m/s].
  [[nodiscard]] static double ramp_speed_bound(const Stage& stage) noexcept;
  [[nodiscard]] static double steady_speed(const Stage& stage) noexcept { return stage.amplitude * stage.angular_frequency; }
  // The largest |displacement| anywhere in the schedule [m]: x = A(t) sin theta with A(t)
  // blended between two segments' amplitudes, so never beyond the larger.
  [[nodiscard]] double peak_displacement() const noexcept;
  // Snapshot times after t = 0: every stride-th turning point (theta = pi/2 + n pi, the
  // count running on across segments), or a segment's own snapshot interval.
  [[nodiscard]] std::vector<double> snapshot_times(int stride) const;

 private:
  // derivative 0: position, 1: velocity, 2: acceleration.
  [[nodiscard]] double evaluate(double t, int derivative) const noexcept;
  std::vector<Stage> stages_;
};

}  // namespace shakebox::boundary
