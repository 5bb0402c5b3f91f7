// A sphere at rest on the shaken floor (thesis 3.3). Peak floor acceleration below
// (7/2) mu g: once rolling without slip the sphere accelerates at 2/7 of the floor's
// acceleration. Above it, it slides and its acceleration is bounded by mu g.
#include <gtest/gtest.h>

#include <cmath>

#include "two_body.hpp"

using namespace shakebox;

namespace {
constexpr double kR = 5e-4;

sim::Simulation on_shaken_floor(double amplitude, double omega) {
  test::Setup s;
  s.box.length = {0.5, 0.05, 0.05};
  s.contacts.particle_materials[0].rolling_friction = 0.0;
  s.contacts.wall_materials[0].rolling_friction = 0.0;
  s.planes[0].motion = boundary::Motion::sinusoidal({1, 0, 0}, amplitude, omega, 0.0);
  const double rho = 2.0 * 1e6 * std::sqrt(kR) / (3.0 * (1.0 - 0.0625));
  const double xi = std::pow(test::sphere_mass(kR) * 10.0 / rho, 2.0 / 3.0);
  s.add(0.25, 0.025, kR - xi, kR);
  return s.build();
}
}  // namespace

TEST(ShakenFloor, RollingSphereFollowsTwoSeventhsOfTheFloor) {
  const double a = 0.025, omega = 20.0;  // 1 g < 3.5 mu g
  auto sim = on_shaken_floor(a, omega);
  ASSERT_EQ(sim.advance(12500), sim::Health::Ok);  // 0.1 s: the start's jolt has settled
  const auto s1 = sim.snapshot(-1);
  EXPECT_GT(std::fabs(s1.vx[0]), 1e-3);  // the floor drives it
  ASSERT_EQ(sim.advance(12500), sim::Health::Ok);
  const auto s2 = sim.snapshot(-1);
  const double floor_dv = a * omega * (std::cos(omega * s2.time) - std::cos(omega * s1.time));
  EXPECT_NEAR(s2.vx[0] - s1.vx[0], 2.0 / 7.0 * floor_dv, 0.01 * std::fabs(floor_dv));
}

TEST(ShakenFloor, AboveTheRollingLimitTheSphereSlidesAtMuG) {
  const double a = 0.025, omega = 60.0;  // 9 g > 3.5 mu g = 2.45 g
  auto sim = on_shaken_floor(a, omega);
  double previous = 0.0;
  double largest = 0.0;
  const double dt = sim.settings().timestep;
  const int stride = 50;
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(sim.advance(stride), sim::Health::Ok);
    const double v = sim.snapshot(-1).vx[0];
    if (k > 0) largest = std::max(largest, std::fabs(v - previous) / (stride * dt));
    previous = v;
  }
  // Coulomb sliding: |a| <= mu g = 7 m/s^2, and it is reached (the floor outruns rolling).
  EXPECT_LE(largest, 0.7 * 10.0 * 1.01);
  EXPECT_GT(largest, 0.7 * 10.0 * 0.9);
}
