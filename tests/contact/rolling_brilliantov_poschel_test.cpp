#include "shakebox/contact/rolling_brilliantov_poschel.hpp"

#include <gtest/gtest.h>

using namespace shakebox::contact;

TEST(RollingBrilliantovPoschel, OpposesSpinWithMagnitudeOfEquation315) {
  // Sphere rolling on a wall: v_omega = R |w x n|; M = -mu_r v_omega F_n w/|w|.
  ContactGeometry g;
  g.normal = {0, 0, 1};
  g.radius_i = 5e-4;
  g.spin_i = {0, 20.0, 0};
  const RollingBrilliantovPoschel law{8.5e-6};
  const double fn = 1e-5;
  const auto m = law.torque(g, fn);
  EXPECT_NEAR(m.y, -8.5e-6 * (5e-4 * 20.0) * fn, 1e-22);
  EXPECT_EQ(m.x, 0.0);
}

TEST(RollingBrilliantovPoschel, SpinAboutTheNormalDoesNotRoll) {
  ContactGeometry g;
  g.normal = {0, 0, 1};
  g.radius_i = 5e-4;
  g.spin_i = {0, 0, 30.0};
  const RollingBrilliantovPoschel law{8.5e-6};
  const auto m = law.torque(g, 1e-5);
  EXPECT_EQ(m.z, 0.0);
}

TEST(RollingBrilliantovPoschel, ZeroSpinGivesZeroTorque) {
  ContactGeometry g;
  g.normal = {0, 0, 1};
  g.radius_i = 5e-4;
  const RollingBrilliantovPoschel law{8.5e-6};
  const auto m = law.torque(g, 1e-5);
  EXPECT_EQ(m.x, 0.0);
  EXPECT_EQ(m.y, 0.0);
  EXPECT_EQ(m.z, 0.0);
}
