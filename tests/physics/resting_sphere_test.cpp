// A sphere resting on the static floor settles at the Hertz static overlap
// xi = (m g / rho_el)^(2/3), rho_el = 2 Y sqrt(R) / (3 (1 - nu^2)) with R_eff = R
// (physics-notes; a common wall bug uses 1 - nu instead of 1 - nu^2).
#include <gtest/gtest.h>

#include <cmath>

#include "two_body.hpp"

using namespace shakebox;

TEST(RestingSphere, SettlesAtTheHertzStaticOverlap) {
  test::Setup s;
  const double r = 3.75e-4;
  s.add(0.02, 0.02, r, r);
  auto sim = s.build();
  ASSERT_EQ(sim.advance(50000), sim::Health::Ok);  // 0.4 s: the bounce decays in ~0.03 s
  const double m = test::sphere_mass(r);
  const double rho = 2.0 * 1e6 * std::sqrt(r) / (3.0 * (1.0 - 0.25 * 0.25));
  const double expected = std::pow(m * 10.0 / rho, 2.0 / 3.0);
  const auto snap = sim.snapshot(-1);
  EXPECT_NEAR(r - snap.z[0], expected, 1e-3 * expected);
  EXPECT_NEAR(snap.x[0], 0.02, 1e-12);
  EXPECT_NEAR(snap.vz[0], 0.0, 1e-6);
}
