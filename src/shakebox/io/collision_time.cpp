#include "shakebox/io/collision_time.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "shakebox/boundary/shaking_schedule.hpp"
#include "shakebox/contact/collision_duration.hpp"

namespace shakebox::io {

double tray_peak_speed(const Config& c) {
  if (c.shaking.segments.empty()) return c.shaking.amplitude * c.shaking.angular_frequency;
  std::vector<boundary::ScheduleSegment> segments;
  for (const auto& s : c.shaking.segments) segments.push_back({s.amplitude, s.angular_frequency, s.duration, s.ramp, s.snapshot_interval});
  return boundary::ShakingSchedule(segments, c.shaking.phase, c.run.duration).peak_speed();
}

double shortest_collision_time(const Config& c) { return collision_time_at(c, tray_peak_speed(c)); }

double collision_time_at(const Config& c, double tray_speed) {
  const double r = c.system.radius_min;
  const double m = c.material.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double rho_el = contact::mixed_elastic_constant(c.material, c.material) * std::sqrt(r / 2.0);
  const double v = std::max({2.0 * tray_speed, std::fabs(c.prepare.velocity_max), std::fabs(c.prepare.velocity_min), 1e-3});
  // A wall stiffer than the spheres (walls.rigid: twice E*) can make its contact the
  // shorter one: R_eff = R, m_eff = m at the same speed.
  const double rho_wall = contact::mixed_elastic_constant(c.material, c.walls) * std::sqrt(r);
  return std::min(contact::hertz_contact_duration(rho_el, m / 2.0, v), contact::hertz_contact_duration(rho_wall, m, v));
}

}  // namespace shakebox::io
