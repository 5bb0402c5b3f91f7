#include "shakebox/contact/normal_hertz_viscoelastic.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace shakebox::contact;

namespace {
ContactGeometry at(double overlap, double rate, double reff) {
  ContactGeometry g;
  g.overlap = overlap;
  g.overlap_rate = rate;
  g.effective_radius = reff;
  return g;
}
}  // namespace

TEST(NormalHertzViscoelastic, ForceScalesAsOverlapToThreeHalves) {
  const NormalHertzViscoelastic law{1e6, 0.0, 1.0};
  const double f1 = law.force(at(1e-6, 0.0, 2e-4));
  const double f2 = law.force(at(4e-6, 0.0, 2e-4));
  EXPECT_NEAR(f2 / f1, 8.0, 1e-12);
}

TEST(NormalHertzViscoelastic, MatchesEquation38) {
  const double y = 1e6, nu = 0.25, a = 8.5e-6, reff = 1.875e-4, xi = 3e-6, rate = 0.02;
  const double rho = 2.0 * y * std::sqrt(reff) / (3.0 * (1.0 - nu * nu));
  const double expected = rho * (std::pow(xi, 1.5) + a * std::sqrt(xi) * rate);
  const NormalHertzViscoelastic law{2.0 * y / (3.0 * (1.0 - nu * nu)), a, 1.0};
  EXPECT_NEAR(law.force(at(xi, rate, reff)), expected, 1e-14 * expected);
  const NormalHertzViscoelastic law_425{2.0 * y / (3.0 * (1.0 - nu * nu)), a, 1.5};
  const double expected_425 = rho * (std::pow(xi, 1.5) + 1.5 * a * std::sqrt(xi) * rate);
  EXPECT_NEAR(law_425.force(at(xi, rate, reff)), expected_425, 1e-14 * expected_425);
}

TEST(NormalHertzViscoelastic, ClampedAtZeroWhileSeparating) {
  const NormalHertzViscoelastic law{1e6, 1e-3, 1.0};
  EXPECT_EQ(law.force(at(1e-6, -10.0, 1e-4)), 0.0);
}
