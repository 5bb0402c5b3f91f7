#include "shakebox/sim/block_balance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace shakebox {
namespace {

// The invariants every split must keep, whatever the times: a partition of 0 .. n in
// order, inner boundaries on kBlockAlign, no block below a quarter of an equal share.
void expect_valid(const std::vector<std::size_t>& split, std::size_t n, bool moved = true) {
  const std::size_t team = split.size() - 1;
  ASSERT_EQ(split.front(), 0u);
  ASSERT_EQ(split.back(), n);
  for (std::size_t t = 0; t < team; ++t) {
    EXPECT_LT(split[t], split[t + 1]);
    EXPECT_GE(static_cast<double>(split[t + 1] - split[t]), 0.25 * static_cast<double>(n) / team - sim::kBlockAlign);
    if (t > 0 && moved) {
      EXPECT_EQ(split[t] % sim::kBlockAlign, 0u);
    }
  }
}

TEST(BlockBalance, EvenBlocksAreTheEqualSplit) {
  std::vector<std::size_t> split(4);
  sim::even_blocks(split, 4000);
  EXPECT_EQ(split, (std::vector<std::size_t>{0, 1333, 2666, 4000}));
}

// Threads whose particles cost 1, 2 and 4 units each: the blocks that take them equal
// times hold 4/7, 2/7 and 1/7 of the particles. Each call moves halfway there, so ten
// calls leave 2^-10 of the first offset, below the rounding to kBlockAlign.
TEST(BlockBalance, ConvergesToEqualTimesForUnequalThreads) {
  const std::size_t n = 70000;
  const double cost[] = {1.0, 2.0, 4.0};
  std::vector<std::size_t> split(4);
  sim::even_blocks(split, n);
  for (int call = 0; call < 10; ++call) {
    std::vector<double> busy(3);
    for (std::size_t t = 0; t < 3; ++t) busy[t] = cost[t] * static_cast<double>(split[t + 1] - split[t]);
    sim::rebalance(split, busy);
    expect_valid(split, n);
  }
  EXPECT_NEAR(static_cast<double>(split[1]), 40000.0, 2.0 * sim::kBlockAlign);
  EXPECT_NEAR(static_cast<double>(split[2]), 60000.0, 2.0 * sim::kBlockAlign);
}

// Equal times: nothing to move, up to the rounding of the inner boundaries.
TEST(BlockBalance, EqualTimesKeepTheSplit) {
  std::vector<std::size_t> split{0, 1000, 2000};
  sim::rebalance(split, std::vector<double>{1e-3, 1e-3});
  EXPECT_EQ(split, (std::vector<std::size_t>{0, 1000, 2000}));
}

// A thread without a measured time (none sampled yet, or a clock that did not move)
// gives no information: the split stays as it is.
TEST(BlockBalance, MissingTimesMoveNothing) {
  std::vector<std::size_t> split{0, 1000, 2000};
  sim::rebalance(split, std::vector<double>{1e-3, 0.0});
  EXPECT_EQ(split, (std::vector<std::size_t>{0, 1000, 2000}));
  sim::rebalance(split, std::vector<double>{std::numeric_limits<double>::quiet_NaN(), 1e-3});
  EXPECT_EQ(split, (std::vector<std::size_t>{0, 1000, 2000}));
}

// A thread that was preempted for a whole time slice reports a huge time: its block
// shrinks, but not below a quarter share, and the split stays a partition.
TEST(BlockBalance, NoisyTimesKeepAValidSplit) {
  std::mt19937 rng(7);
  std::lognormal_distribution<double> noise(0.0, 2.0);
  for (std::size_t team : {2u, 3u, 5u}) {
    for (std::size_t n : {40u, 300u, 4000u}) {
      std::vector<std::size_t> split(team + 1);
      sim::even_blocks(split, n);
      const auto even = split;
      for (int call = 0; call < 200; ++call) {
        std::vector<double> busy(team);
        for (double& b : busy) b = 1e-4 * noise(rng);
        sim::rebalance(split, busy);
        expect_valid(split, n, n >= 4 * sim::kBlockAlign * team);
      }
      // Too few particles per thread to move on the alignment: the even split stays.
      if (n < 4 * sim::kBlockAlign * team) {
        EXPECT_EQ(split, even);
      }
    }
  }
}

}  // namespace
}  // namespace shakebox
