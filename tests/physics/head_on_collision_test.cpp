// Thesis 3.5.2 and physics-notes: a head-on collision of identical spheres in vacuum
// exchanges their momenta; without dissipation it conserves kinetic energy; with the
// viscoelastic law the restitution follows the Mueller-Poeschel Pade approximant in
// delta = c A (rho_el / m_eff)^(2/5) v^(1/5), and the elastic contact lasts 3.218 T*.
#include <gtest/gtest.h>

#include <cmath>

#include "two_body.hpp"

using namespace shakebox;

namespace {
constexpr double kR = 5e-4;
constexpr double kV = 0.5;

test::Setup head_on(double dissipation, double factor, double dt) {
  test::Setup s;
  s.settings.gravity = {0, 0, 0};
  s.settings.timestep = dt;
  s.contacts.particle_materials[0].dissipation = dissipation;
  s.contacts.selection.dissipation_factor = factor;
  s.add(0.010, 0.025, 0.025, kR, kV);
  s.add(0.0115, 0.025, 0.025, kR, 0.0);
  return s;
}

double rho_el() { return 2.0 * 1e6 / (3.0 * (1.0 - 0.0625)) * std::sqrt(kR / 2.0); }

double pade_restitution(double delta) {
  const double x = std::sqrt(delta);
  const double a1 = 0.501086, b2 = 1.15345, b3 = 0.577977, b4 = 0.532178;
  return (1.0 + a1 * x) / (1.0 + a1 * x + b2 * x * x + b3 * x * x * x + b4 * x * x * x * x);
}

// Runs until the pair has separated; returns the velocities of both.
std::pair<double, double> collide(sim::Simulation& sim, std::int64_t steps) {
  EXPECT_EQ(sim.advance(steps), sim::Health::Ok) << sim.health_message();
  const auto snap = sim.snapshot(-1);
  return {snap.vx[0], snap.vx[1]};
}
}  // namespace

TEST(HeadOnCollision, ElasticSpheresExchangeMomentumAndKeepEnergy) {
  auto s = head_on(0.0, 1.0, 1e-6);
  auto sim = s.build();
  const double e0 = sim.energies().kinetic;
  const auto [v1, v2] = collide(sim, 4000);  // 1 mm gap closes in 2 ms, contact ~0.75 ms
  // Velocity Verlet with about 750 steps per contact: errors of order (dt/t_c)^2 ~ 1e-6.
  EXPECT_NEAR(v1, 0.0, 1e-4 * kV);
  EXPECT_NEAR(v2, kV, 1e-4 * kV);
  EXPECT_NEAR(sim.energies().kinetic, e0, 1e-6 * e0);
  EXPECT_GT(sim.overlaps().max_overlap, 0.0);
}

TEST(HeadOnCollision, ViscoelasticRestitutionMatchesPadeApproximant) {
  const double m_eff = test::sphere_mass(kR) / 2.0;
  for (double factor : {1.0, 1.5}) {
    auto s = head_on(8.5e-6, factor, 5e-7);
    auto sim = s.build();
    const auto [v1, v2] = collide(sim, 8000);
    const double eps = (v2 - v1) / kV;
    const double delta = factor * 8.5e-6 * std::pow(rho_el() / m_eff, 0.4) * std::pow(kV, 0.2);
    ASSERT_LT(delta, 0.15);  // the approximant's range
    // Pade good to ~1e-4; integration error with ~1500 steps per contact below that.
    EXPECT_NEAR(eps, pade_restitution(delta), 5e-4) << "dissipation factor " << factor;
  }
}

TEST(HeadOnCollision, ElasticContactLastsTheHertzDuration) {
  const double m_eff = test::sphere_mass(kR) / 2.0;
  const double t_star = std::pow(m_eff / rho_el(), 0.4) * std::pow(kV, -0.2);
  auto s = head_on(0.0, 1.0, 1e-7);
  auto sim = s.build();
  // Step through the collision and time the span with a positive overlap.
  double first = -1.0, last = -1.0;
  for (int k = 0; k < 40000; ++k) {
    sim.advance(1);
    const auto snap = sim.snapshot(-1);
    const double gap = snap.x[1] - snap.x[0] - 2 * kR;
    if (gap < 0 && first < 0) first = sim.time();
    if (gap < 0) last = sim.time();
    if (first > 0 && gap > 0) break;
  }
  ASSERT_GT(first, 0.0);
  EXPECT_NEAR(last - first, 3.218065 * t_star, 2e-7 + 1e-3 * t_star);
}
