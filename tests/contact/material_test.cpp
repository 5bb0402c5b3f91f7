#include "shakebox/contact/material.hpp"

#include <gtest/gtest.h>

using namespace shakebox::contact;

TEST(Material, EqualMaterialsGiveBackEquation37) {
  Material m;
  m.youngs_modulus = 1e6;
  m.poisson_ratio = 0.25;
  EXPECT_NEAR(mixed_elastic_constant(m, m), 2.0 * 1e6 / (3.0 * (1.0 - 0.0625)), 1e-9);
}

TEST(Material, UnlikeMaterialsMixByComplianceAndMeanDissipation) {
  Material a, b;
  a.youngs_modulus = 1e6;
  a.poisson_ratio = 0.0;
  b.youngs_modulus = 3e6;
  b.poisson_ratio = 0.0;
  a.dissipation = 1e-5;
  b.dissipation = 3e-5;
  // 1/E* = 1/1e6 + 1/3e6 = 4/3e6 -> E* = 7.5e5; eq. 3.7's Y/(1-nu^2) is 2 E*.
  EXPECT_NEAR(mixed_elastic_constant(a, b), 2.0 / 3.0 * 1.5e6, 1e-6);
  EXPECT_DOUBLE_EQ(mixed_dissipation(a, b), 2e-5);
}
