// The thesis' scheme (Verlet for translation, eq. 3.26/3.27; Euler for rotation,
// eq. 3.22/3.23) against the same closed forms as velocity Verlet: momentum exchange and
// energy of an elastic head-on collision, and the 5/7 rolling speed of a launched sphere;
// and the no-jumping switch (eq. 3.28) keeps every centre at or below its radius.
#include <gtest/gtest.h>

#include <cmath>

#include "two_body.hpp"

using namespace shakebox;

TEST(ThesisIntegrator, ElasticHeadOnCollisionExchangesMomentumAndKeepsEnergy) {
  test::Setup s;
  s.settings.gravity = {0, 0, 0};
  s.settings.timestep = 1e-6;
  s.settings.scheme = integrate::Scheme::Thesis;
  s.contacts.particle_materials[0].dissipation = 0.0;
  s.add(0.010, 0.025, 0.025, 5e-4, 0.5);
  s.add(0.0115, 0.025, 0.025, 5e-4, 0.0);
  auto sim = s.build();
  const double e0 = sim.energies().kinetic;
  ASSERT_EQ(sim.advance(4000), sim::Health::Ok);
  const auto snap = sim.snapshot(-1);
  // Verlet is second order in translation: with ~750 steps per contact the errors are of
  // order (dt/t_c)^2; eq. 3.27's velocity is a first-order estimate, hence 1e-3.
  EXPECT_NEAR(snap.vx[0], 0.0, 1e-3 * 0.5);
  EXPECT_NEAR(snap.vx[1], 0.5, 1e-3 * 0.5);
  EXPECT_NEAR(sim.energies().kinetic, e0, 2e-3 * e0);
}

TEST(ThesisIntegrator, LaunchedSphereRollsAtFiveSevenths) {
  test::Setup s;
  s.box.length = {0.5, 0.05, 0.05};
  s.settings.scheme = integrate::Scheme::Thesis;
  s.contacts.particle_materials[0].rolling_friction = 0.0;
  s.contacts.wall_materials[0].rolling_friction = 0.0;
  const double r = 5e-4;
  const double rho = 2.0 * 1e6 * std::sqrt(r) / (3.0 * (1.0 - 0.0625));
  const double xi = std::pow(test::sphere_mass(r) * 10.0 / rho, 2.0 / 3.0);
  s.add(0.01, 0.025, r - xi, r, 0.05);
  auto sim = s.build();
  ASSERT_EQ(sim.advance(25000), sim::Health::Ok);
  EXPECT_NEAR(sim.snapshot(-1).vx[0], 5.0 / 7.0 * 0.05, 2e-3 * 0.05);
}

TEST(ConfineToFloor, NoCentreRisesAboveItsRadius) {
  test::Setup s;
  s.settings.confine_to_floor = true;
  s.planes[0].motion = boundary::Motion::sinusoidal({1, 0, 0}, 0.025, 20.0, 0.0);
  // Two spheres driven into each other: without the switch one would be lifted.
  s.add(0.010, 0.025, 5e-4, 5e-4, 0.3);
  s.add(0.0112, 0.025, 2.5e-4, 2.5e-4, -0.3);
  auto sim = s.build();
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(sim.advance(200), sim::Health::Ok);
    const auto snap = sim.snapshot(-1);
    for (std::size_t i = 0; i < snap.size(); ++i) EXPECT_LE(snap.z[i], snap.radius[i]);
  }
}
