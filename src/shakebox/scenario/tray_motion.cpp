#include "shakebox/scenario/tray_motion.hpp"

#include "shakebox/io/collision_time.hpp"
#include "shakebox/scenario/tray/tray_run.hpp"

namespace shakebox::scenario {

std::shared_ptr<const boundary::ShakingSchedule> tray_schedule(const io::Config& c) {
  if (c.shaking.segments.empty()) return nullptr;
  std::vector<boundary::ScheduleSegment> segments;
  for (const auto& s : c.shaking.segments) {
    segments.push_back({s.amplitude, s.angular_frequency, s.duration, s.ramp, s.snapshot_interval});
  }
  return std::make_shared<const boundary::ShakingSchedule>(segments, c.shaking.phase, c.run.duration);
}

namespace {
bool single_sinusoid(const io::Config& c) {
  return c.shaking.segments.empty() ||
         (c.shaking.segments.size() == 1 && c.shaking.segments[0].ramp == 0.0 && c.shaking.segments[0].snapshot_interval == 0.0);
}
}  // namespace

boundary::Motion tray_motion(const io::Config& c) {
  if (single_sinusoid(c)) {
    // [shaking] holds the only segment's amplitude and frequency.
    if (!(c.shaking.amplitude > 0.0)) return boundary::Motion{};
    return boundary::Motion::sinusoidal({1, 0, 0}, c.shaking.amplitude, c.shaking.angular_frequency, c.shaking.phase);
  }
  return boundary::Motion::scheduled({1, 0, 0}, tray_schedule(c));
}

std::vector<double> tray_snapshot_times(const io::Config& c) {
  if (single_sinusoid(c) || c.output.snapshot_interval > 0.0) {
    return snapshot_times(c.shaking.angular_frequency, c.shaking.phase, c.output.snapshot_turning_points,
                          c.output.snapshot_interval, c.run.duration);
  }
  return tray_schedule(c)->snapshot_times(c.output.snapshot_turning_points);
}

sim::StepClock run_clock(const io::Config& c) {
  const auto schedule = c.run.timestep_auto ? tray_schedule(c) : nullptr;
  if (!schedule) return sim::StepClock(c.run.timestep, {});
  const auto step_for = [&](double tray_speed) {
    return io::collision_time_at(c, tray_speed) / io::kAutoStepsPerCollision;
  };
  std::vector<sim::StepClock::Change> changes;
  for (const auto& g : schedule->stages()) {
    if (g.ramp_end > g.begin) changes.push_back({g.begin, step_for(boundary::ShakingSchedule::ramp_speed_bound(g))});
    changes.push_back({g.ramp_end, step_for(boundary::ShakingSchedule::steady_speed(g))});
  }
  return sim::StepClock(changes.front().timestep, changes);
}

}  // namespace shakebox::scenario
