// Analytic cases of the binning-free density profile (thesis appendix A) and of the
// covered-width fraction: single extents, overlaps, the periodic wrap, exact integrals.
#include "shakebox/analysis/density_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace shakebox::analysis {
namespace {

TEST(CountProfile, OneParticleIsOneOverItsExtent) {
  const std::vector<double> x{0.1}, r{0.01};
  const StepProfile p = count_profile(x, r, 0.4, true);
  ASSERT_EQ(p.edges.size(), 4u);
  EXPECT_DOUBLE_EQ(p.edges[1], 0.09);
  EXPECT_DOUBLE_EQ(p.edges[2], 0.11);
  EXPECT_EQ(p.values, (std::vector<double>{0.0, 1.0, 0.0}));
  EXPECT_EQ(p.at(0.0899), 0.0);
  EXPECT_EQ(p.at(0.0901), 1.0);
  EXPECT_EQ(p.at(0.1), 1.0);
  EXPECT_EQ(p.at(0.1101), 0.0);
}

TEST(CountProfile, ExtentWrapsAtThePeriodicEdge) {
  const std::vector<double> x{0.005}, r{0.01};
  const StepProfile p = count_profile(x, r, 0.4, true);
  EXPECT_EQ(p.at(0.0), 1.0);
  EXPECT_EQ(p.at(0.0149), 1.0);
  EXPECT_EQ(p.at(0.0151), 0.0);
  EXPECT_EQ(p.at(0.3949), 0.0);
  EXPECT_EQ(p.at(0.3951), 1.0);
  EXPECT_EQ(p.at(0.3999), 1.0);
  EXPECT_DOUBLE_EQ(p.edges.front(), 0.0);
  EXPECT_DOUBLE_EQ(p.edges.back(), 0.4);
  // The same sphere just inside the upper edge wraps the other way.
  const std::vector<double> x2{0.398};
  const StepProfile q = count_profile(x2, r, 0.4, true);
  EXPECT_EQ(q.at(0.005), 1.0);
  EXPECT_EQ(q.at(0.0085), 0.0);
  EXPECT_EQ(q.at(0.389), 1.0);
}

TEST(CountProfile, WithoutPeriodicityTheExtentIsCut) {
  const std::vector<double> x{0.005}, r{0.01};
  const StepProfile p = count_profile(x, r, 0.4, false);
  EXPECT_EQ(p.at(0.001), 1.0);
  EXPECT_EQ(p.at(0.399), 0.0);
}

TEST(CountProfile, TwoOverlappingExtentsGiveTwo) {
  const std::vector<double> x{0.1, 0.105}, r{0.01, 0.01};
  const StepProfile p = count_profile(x, r, 0.4, true);
  EXPECT_EQ(p.at(0.092), 1.0);
  EXPECT_EQ(p.at(0.1), 2.0);
  EXPECT_EQ(p.at(0.112), 1.0);
  EXPECT_EQ(p.at(0.116), 0.0);
  EXPECT_EQ(p.values, (std::vector<double>{0.0, 1.0, 2.0, 1.0, 0.0}));
}

TEST(CountProfile, TouchingExtentsLeaveNoStepBetweenThem) {
  // Binary fractions, so that one sphere's end is exactly the other's start.
  const std::vector<double> x{0.25, 0.375}, r{0.0625, 0.0625};
  const StepProfile p = count_profile(x, r, 1.0, true);
  EXPECT_EQ(p.values, (std::vector<double>{0.0, 1.0, 0.0}));
}

TEST(CountProfile, IntegralIsTheSumOfDiametersAndCellAveragesAreExact) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-0.1, 0.5), ur(0.00025, 0.0005);
  std::vector<double> x(500), r(500);
  double diameters = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    r[i] = ur(rng);
    diameters += 2.0 * r[i];
  }
  const StepProfile p = count_profile(x, r, 0.4, true);
  double integral = 0.0;
  for (std::size_t k = 0; k < p.values.size(); ++k) integral += p.values[k] * (p.edges[k + 1] - p.edges[k]);
  EXPECT_NEAR(integral, diameters, 1e-12);
  const auto cells = p.cell_average(800);
  double sum = 0.0;
  for (double c : cells) sum += c * 0.4 / 800.0;
  EXPECT_NEAR(sum, diameters, 1e-12);
}

TEST(StepProfile, CellAverageSplitsAPieceAcrossCells) {
  const std::vector<double> x{0.1}, r{0.01};
  const auto cells = count_profile(x, r, 0.4, true).cell_average(10);  // cells of 0.04 m
  const std::vector<double> x2{0.12}, r2{0.005};  // [0.115, 0.125): 0.005 in cell 2, 0.005 in cell 3
  const auto split = count_profile(x2, r2, 0.4, true).cell_average(10);
  EXPECT_NEAR(split[2], 0.005 / 0.04, 1e-12);
  EXPECT_NEAR(split[3], 0.005 / 0.04, 1e-12);
  EXPECT_NEAR(cells[2], 0.02 / 0.04, 1e-12);  // [0.08, 0.12) holds all of [0.09, 0.11): half full
  EXPECT_NEAR(cells[1], 0.0, 1e-12);
  EXPECT_NEAR(cells[3], 0.0, 1e-12);
}

TEST(CoveredFraction, ChordOverWidthAtTheCentre) {
  const std::vector<double> x{0.1 + 0.0005}, r{0.005};  // centred on a cell centre of 1 mm cells
  const auto c = covered_fraction(x, r, 0.4, 0.02, true, 400);
  EXPECT_NEAR(c[100], 2.0 * 0.005 / 0.02, 1e-12);
  EXPECT_NEAR(c[103], 2.0 * std::sqrt(0.005 * 0.005 - 0.003 * 0.003) / 0.02, 1e-12);
  EXPECT_EQ(c[106], 0.0);
}

TEST(CoveredFraction, MeanIsThePackingFractionOfKnownDiscs) {
  // Discs of radius R cover pi R^2 each, so the mean over x is N pi R^2 / (lx ly).
  const std::vector<double> x{0.05, 0.2, 0.399}, r{0.004, 0.006, 0.003};
  const auto c = covered_fraction(x, r, 0.4, 0.02, true, 40000);
  double mean = 0.0;
  for (double v : c) mean += v / 40000.0;
  double area = 0.0;
  for (double radius : r) area += std::numbers::pi * radius * radius;
  // The midpoint rule misses a little near each disc's edge, where the chord is steep.
  EXPECT_NEAR(mean, area / (0.4 * 0.02), 1e-4 * area / (0.4 * 0.02));
  // The disc at x = 0.399 wraps: its chord shows at x = 0.001 as well.
  EXPECT_GT(c[10], 0.0);
}

TEST(CoveredFraction, ASingleDiscNeverCoversMoreThanItsDiameter) {
  const std::vector<double> x{0.2}, r{0.0004};
  const auto c = covered_fraction(x, r, 0.4, 0.02, false, 4000);
  for (double v : c) EXPECT_LE(v, 0.0008 / 0.02 + 1e-15);
}

}  // namespace
}  // namespace shakebox::analysis
