// The duration of the shortest collision a config's tray expects (eq. 3.19): the two
// smallest spheres meeting at twice the tray's peak speed (or the preparation's fastest),
// and the time step run.timestep = "auto" takes from it.
#pragma once

#include "shakebox/io/config.hpp"

namespace shakebox::io {

// The thesis' 8e-6 s is 1/16.2 of this duration for its spheres (0.25 mm at 2 A omega = 1 m/s:
// 1.30e-4 s), inside the 1/20-1/15 of its section 3.5.1; "auto" takes 1/16 (8.1e-6 s there).
inline constexpr double kAutoStepsPerCollision = 16.0;

// The tray's largest speed [m/s]: A omega, or the schedule's bound.
[[nodiscard]] double tray_peak_speed(const Config& config);

// [s]
[[nodiscard]] double shortest_collision_time(const Config& config);
// The same at a given tray speed [m/s] (a stretch of a schedule) [s].
[[nodiscard]] double collision_time_at(const Config& config, double tray_speed);

}  // namespace shakebox::io
