// The tray's motion as the config gives it: one sinusoid ([shaking]) or the schedule of
// [[shaking.segment]] tables (boundary/shaking_schedule.hpp), and what follows from it.
#pragma once

#include <memory>
#include <vector>

#include "shakebox/boundary/motion.hpp"
#include "shakebox/boundary/shaking_schedule.hpp"
#include "shakebox/io/config.hpp"
#include "shakebox/sim/step_clock.hpp"

namespace shakebox::scenario {

// The schedule of the config's segments; null without segments. Throws ScheduleError.
[[nodiscard]] std::shared_ptr<const boundary::ShakingSchedule> tray_schedule(const io::Config& config);

// The floor's and walls' motion along x: a single segment without a ramp stays the plain
// sinusoid, evaluated as cheaply as [shaking] alone.
[[nodiscard]] boundary::Motion tray_motion(const io::Config& config);

// Snapshot times after t = 0: output.snapshot_interval if > 0, else every
// output.snapshot_turning_points-th turning point of the segment the tray is in, or that
// segment's own snapshot_interval.
[[nodiscard]] std::vector<double> tray_snapshot_times(const io::Config& config);

// The run's time steps: run.timestep throughout, or with run.timestep = "auto" under a
// schedule, each stretch of the shaking its own (1/16 of the collision duration at twice
// its largest tray speed: a segment's ramp bounded as a whole, then A omega), so a slower
// segment takes its longer step only once its ramp is over.
[[nodiscard]] sim::StepClock run_clock(const io::Config& config);

}  // namespace shakebox::scenario
