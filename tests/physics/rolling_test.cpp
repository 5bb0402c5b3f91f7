// Thesis 3.5.2 / fig. 3.19 and physics-notes: a sphere launched without spin on a plate
// slides until it rolls at 5/7 of its speed (angular momentum about the contact point is
// conserved); with mu_r = 0 it then rolls forever; with the torque of eq. 3.15 its speed
// decays exponentially at 5 mu_r g / (7 R), so the larger mu_r the sooner it stops.
#include <gtest/gtest.h>

#include <cmath>

#include "two_body.hpp"

using namespace shakebox;

namespace {
constexpr double kR = 5e-4;
constexpr double kV0 = 0.05;

sim::Simulation launched(double mu_r) {
  test::Setup s;
  s.box.length = {0.5, 0.05, 0.05};
  s.contacts.particle_materials[0].rolling_friction = mu_r;
  s.contacts.wall_materials[0].rolling_friction = mu_r;
  // Resting at its static overlap, so that no bounce disturbs the launch.
  const double rho = 2.0 * 1e6 * std::sqrt(kR) / (3.0 * (1.0 - 0.0625));
  const double xi = std::pow(test::sphere_mass(kR) * 10.0 / rho, 2.0 / 3.0);
  s.add(0.01, 0.025, kR - xi, kR, kV0);
  return s.build();
}
}  // namespace

TEST(Rolling, LaunchedSphereRollsAtFiveSeventhsAndKeepsRolling) {
  auto sim = launched(0.0);
  ASSERT_EQ(sim.advance(25000), sim::Health::Ok);  // 0.2 s: sliding ends within ~1 ms
  const auto a = sim.snapshot(-1);
  EXPECT_NEAR(a.vx[0], 5.0 / 7.0 * kV0, 1e-3 * kV0);
  EXPECT_NEAR(a.wy[0] * kR, a.vx[0], 1e-3 * kV0);  // rolling: v = w R
  ASSERT_EQ(sim.advance(125000), sim::Health::Ok);  // 1 s more
  const auto b = sim.snapshot(-1);
  EXPECT_NEAR(b.vx[0], a.vx[0], 1e-4 * kV0);
}

TEST(Rolling, RollingFrictionDecaysTheSpeedAtTheRigidBodyRate) {
  const double mu_r = 8.5e-5;
  auto sim = launched(mu_r);
  ASSERT_EQ(sim.advance(25000), sim::Health::Ok);
  const auto a = sim.snapshot(-1);
  ASSERT_EQ(sim.advance(125000), sim::Health::Ok);  // 1 s
  const auto b = sim.snapshot(-1);
  const double rate = std::log(a.vx[0] / b.vx[0]) / (b.time - a.time);
  const double expected = 5.0 * mu_r * 10.0 / (7.0 * kR);
  // The rigid-body rate neglects the contact's compliance (xi / R ~ 1e-3).
  EXPECT_NEAR(rate, expected, 0.01 * expected);
}

TEST(Rolling, LargerRollingFrictionStopsSooner) {
  double previous = 1e9;
  for (double mu_r : {0.0, 2e-5, 8.5e-5, 3e-4}) {
    auto sim = launched(mu_r);
    ASSERT_EQ(sim.advance(125000), sim::Health::Ok);
    const double travelled = sim.snapshot(-1).x[0] - 0.01;
    EXPECT_LT(travelled, previous) << "mu_r = " << mu_r;
    previous = travelled;
  }
}
