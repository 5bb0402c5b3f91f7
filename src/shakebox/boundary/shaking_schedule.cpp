// The shaking schedule's stages and their evaluation (derivation in the header).
#include "shakebox/boundary/shaking_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shakebox::boundary {
namespace {

constexpr double kPi = std::numbers::pi;

// The blend s(u) = 3u^2 - 2u^3, its derivatives and its integral S(u) = u^3 - u^4 / 2.
double blend(double u) { return u * u * (3.0 - 2.0 * u); }
double blend_d1(double u) { return 6.0 * u * (1.0 - u); }
double blend_d2(double u) { return 6.0 - 12.0 * u; }
double blend_integral(double u) { return u * u * u * (1.0 - 0.5 * u); }

// A(t), theta(t) and their first two time derivatives inside stage g.
struct Kinematics {
  double a = 0.0, a1 = 0.0, a2 = 0.0;
  double theta = 0.0, theta1 = 0.0, theta2 = 0.0;
};

Kinematics kinematics(const ShakingSchedule::Stage& g, double t) {
  Kinematics k;
  if (t >= g.ramp_end || g.ramp_end <= g.begin) {
    k.a = g.amplitude;
    k.theta = g.angular_frequency * t + g.phase;
    k.theta1 = g.angular_frequency;
    return k;
  }
  const double tau = g.ramp_end - g.begin;
  const double u = std::max(0.0, (t - g.begin) / tau);
  const double da = g.amplitude - g.from_amplitude, dw = g.angular_frequency - g.from_frequency;
  k.a = g.from_amplitude + da * blend(u);
  k.a1 = da * blend_d1(u) / tau;
  k.a2 = da * blend_d2(u) / (tau * tau);
  k.theta = g.theta_begin + g.from_frequency * (t - g.begin) + dw * tau * blend_integral(u);
  k.theta1 = g.from_frequency + dw * blend(u);
  k.theta2 = dw * blend_d1(u) / tau;
  return k;
}

}  // namespace

ShakingSchedule::ShakingSchedule(const std::vector<ScheduleSegment>& segments, double phase, double duration) {
  if (segments.empty()) throw ScheduleError(0, "segment", "a schedule needs at least one segment");
  double t = 0.0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const ScheduleSegment& s = segments[k];
    const bool last = k + 1 == segments.size();
    if (!(s.amplitude > 0.0)) throw ScheduleError(k, "amplitude", "must be > 0");
    if (!(s.angular_frequency > 0.0)) throw ScheduleError(k, "angular_frequency", "must be > 0");
    if (!last && !(s.duration > 0.0)) throw ScheduleError(k, "duration", "must be > 0");
    if (s.ramp < 0.0) throw ScheduleError(k, "ramp", "must be >= 0");
    Stage g;
    g.begin = t;
    g.end = last ? duration : t + s.duration;
    if (!(g.end > g.begin)) {
      throw ScheduleError(k, "duration", "the segment starts at t = " + std::to_string(g.begin) +
                                             " s, not before run.duration = " + std::to_string(duration) + " s");
    }
    if (s.ramp > g.end - g.begin) throw ScheduleError(k, "ramp", "longer than the segment");
    g.ramp_end = g.begin + s.ramp;
    g.amplitude = s.amplitude;
    g.angular_frequency = s.angular_frequency;
    g.snapshot_interval = s.snapshot_interval;
    if (k == 0) {
      g.from_amplitude = 0.0;  // from rest
      g.from_frequency = s.angular_frequency;
      g.theta_begin = phase;
      if (s.ramp == 0.0) g.phase = phase;  // the single sinusoid of [shaking]
    } else {
      const Stage& p = stages_.back();
      const Kinematics before = kinematics(p, g.begin);
      g.from_amplitude = before.a;
      g.from_frequency = before.theta1;
      g.theta_begin = before.theta;
      if (s.ramp == 0.0) {
        // Same position, same direction of motion: theta on the branch with cos of the same sign.
        const double x = before.a * std::sin(before.theta);
        if (std::fabs(x) > s.amplitude) {
          throw ScheduleError(k, "ramp", "the tray is at x = " + std::to_string(x) + " m when the segment starts, beyond its amplitude " +
                                             std::to_string(s.amplitude) + " m: give it a ramp (or change the durations)");
        }
        double theta = std::asin(x / s.amplitude);
        if (std::cos(before.theta) < 0.0) theta = kPi - theta;
        theta += 2.0 * kPi * std::round((before.theta - theta) / (2.0 * kPi));  // stay near the old phase
        g.theta_begin = theta;
        g.phase = theta - s.angular_frequency * g.begin;
      }
    }
    if (s.ramp > 0.0) {
      // theta at the ramp's end: theta_begin + tau (omega0 + omega_k) / 2 (S(1) = 1/2).
      const double theta_end = g.theta_begin + s.ramp * 0.5 * (g.from_frequency + g.angular_frequency);
      g.phase = theta_end - g.angular_frequency * g.ramp_end;
    }
    stages_.push_back(g);
    t = g.end;
    if (!last && t >= duration) {
      throw ScheduleError(k, "duration", "the segments up to this one end at t = " + std::to_string(t) +
                                             " s, not before run.duration = " + std::to_string(duration) + " s");
    }
  }
}

const ShakingSchedule::Stage& ShakingSchedule::stage_at(double t) const noexcept {
  // A handful of segments: a linear scan from the end is as fast as a search.
  for (std::size_t k = stages_.size(); k-- > 1;) {
    if (t >= stages_[k].begin) return stages_[k];
  }
  return stages_.front();
}

double ShakingSchedule::evaluate(double t, int derivative) const noexcept {
  if (stages_.empty()) return 0.0;
  const Kinematics k = kinematics(stage_at(t), t);
  const double s = std::sin(k.theta), c = std::cos(k.theta);
  switch (derivative) {
    case 0: return k.a * s;
    case 1: return k.a1 * s + k.a * k.theta1 * c;
    default:
      return k.a2 * s + 2.0 * k.a1 * k.theta1 * c + k.a * k.theta2 * c - k.a * k.theta1 * k.theta1 * s;
  }
}

double ShakingSchedule::phase_angle(double t) const noexcept {
  return stages_.empty() ? 0.0 : kinematics(stage_at(t), t).theta;
}

double ShakingSchedule::ramp_speed_bound(const Stage& g) noexcept {
  const double a = std::max(g.amplitude, g.from_amplitude), w = std::max(g.angular_frequency, g.from_frequency);
  const double tau = g.ramp_end - g.begin;
  // |A' sin| + |A theta' cos| <= |dA| max s' / tau + max A max omega, max s' = 3/2.
  const double ramp = tau > 0.0 ? 1.5 * std::fabs(g.amplitude - g.from_amplitude) / tau : 0.0;
  return ramp + a * w;
}

double ShakingSchedule::peak_speed() const noexcept {
  double v = 0.0;
  for (const Stage& g : stages_) v = std::max(v, ramp_speed_bound(g));
  return v;
}

double ShakingSchedule::peak_displacement() const noexcept {
  double x = 0.0;
  for (const Stage& g : stages_) x = std::max({x, std::fabs(g.amplitude), std::fabs(g.from_amplitude)});
  return x;
}

std::vector<double> ShakingSchedule::snapshot_times(int stride) const {
  std::vector<double> times;
  stride = std::max(stride, 1);
  long turning = 0;  // turning points passed so far, over the whole schedule
  for (const Stage& g : stages_) {
    // A segment's end is the next one's start, which takes the snapshots from there on.
    const bool last = &g == &stages_.back();
    const double end = last ? g.end * (1.0 + 1e-12) : g.end * (1.0 - 1e-12);
    if (g.snapshot_interval > 0.0) {
      for (long j = 1;; ++j) {
        const double t = g.begin + static_cast<double>(j) * g.snapshot_interval;
        if (t > end) break;
        times.push_back(t);
      }
      continue;
    }
    // Turning points where theta crosses pi/2 + n pi; theta rises monotonically (theta' > 0).
    const auto level = [](long n) { return 0.5 * kPi + static_cast<double>(n) * kPi; };
    long n = static_cast<long>(std::floor((phase_angle(g.begin) - 0.5 * kPi) / kPi)) + 1;
    for (;; ++n) {
      const double target = level(n);
      double t = 0.0;
      const double steady = (target - g.phase) / g.angular_frequency;
      if (steady >= g.ramp_end) {
        t = steady;
      } else {
        // Inside the ramp: bisection on theta(t) = target.
        double lo = g.begin, hi = g.ramp_end;
        for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++it) {
          const double mid = 0.5 * (lo + hi);
          (kinematics(g, mid).theta < target ? lo : hi) = mid;
        }
        t = 0.5 * (lo + hi);
      }
      if (t > end) break;
      if (t <= g.begin) continue;
      if (turning % stride == 0) times.push_back(t);
      ++turning;
    }
  }
  return times;
}

}  // namespace shakebox::boundary
