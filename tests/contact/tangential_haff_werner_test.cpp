#include "shakebox/contact/tangential_haff_werner.hpp"

#include <gtest/gtest.h>

using namespace shakebox::contact;

namespace {
ContactGeometry sliding(double vx) {
  ContactGeometry g;
  g.normal = {0, 0, 1};
  g.surface_velocity = {vx, 0, 0.3};  // the normal part must be ignored
  return g;
}
}  // namespace

TEST(TangentialHaffWerner, ViscousBelowTheCoulombLimit) {
  const TangentialHaffWerner law{0.007, 0.7};
  TangentialHaffWerner::State s;
  const auto f = law.force(sliding(1e-4), 1.0, s);
  EXPECT_NEAR(f.x, -0.007 * 1e-4, 1e-18);
  EXPECT_EQ(f.z, 0.0);
}

TEST(TangentialHaffWerner, CappedByCoulombFriction) {
  const TangentialHaffWerner law{0.007, 0.7};
  TangentialHaffWerner::State s;
  const double fn = 5e-6;
  const auto f = law.force(sliding(-0.1), fn, s);
  EXPECT_NEAR(f.x, 0.7 * fn, 1e-18);
}

TEST(TangentialHaffWerner, NoForceWithoutSliding) {
  const TangentialHaffWerner law{0.007, 0.7};
  TangentialHaffWerner::State s;
  const auto f = law.force(sliding(0.0), 1.0, s);
  EXPECT_EQ(f.x, 0.0);
  EXPECT_EQ(f.y, 0.0);
}
