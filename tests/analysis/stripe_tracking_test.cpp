// Stripe history (thesis 3.5.4): overlap across the periodic edge, merges and splits
// found by matching successive snapshots, and the onset time.
#include "shakebox/analysis/stripe_tracking.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace shakebox::analysis {
namespace {

Stripe stripe(double begin, double end, double length = 0.4) {
  Stripe s;
  s.begin = begin;
  s.end = end;
  s.width = end >= begin ? end - begin : end + length - begin;
  s.center = begin + 0.5 * s.width;
  if (s.center >= length) s.center -= length;
  return s;
}

int count(const std::vector<StripeEvent>& events, StripeEvent::Kind kind) {
  int n = 0;
  for (const auto& e : events) n += e.kind == kind;
  return n;
}

TEST(StripesOverlap, AcrossThePeriodicEdge) {
  EXPECT_TRUE(stripes_overlap(stripe(0.39, 0.01), stripe(0.005, 0.02), 0.4));
  EXPECT_TRUE(stripes_overlap(stripe(0.39, 0.01), stripe(0.38, 0.395), 0.4));
  EXPECT_FALSE(stripes_overlap(stripe(0.39, 0.01), stripe(0.02, 0.05), 0.4));
  EXPECT_FALSE(stripes_overlap(stripe(0.1, 0.2), stripe(0.2, 0.3), 0.4));  // touching only
}

TEST(MatchStripes, TwoStripesOverlappingOneLaterAreAMerge) {
  const auto events = match_stripes({stripe(0.10, 0.12), stripe(0.13, 0.15), stripe(0.3, 0.32)},
                                    {stripe(0.11, 0.14), stripe(0.305, 0.325)}, 5.0, 0.4);
  ASSERT_EQ(count(events, StripeEvent::Kind::merge), 1);
  EXPECT_EQ(count(events, StripeEvent::Kind::split), 0);
  for (const auto& e : events) {
    if (e.kind != StripeEvent::Kind::merge) continue;
    EXPECT_EQ(e.stripes, 2);
    EXPECT_DOUBLE_EQ(e.time, 5.0);
    EXPECT_NEAR(e.position, 0.125, 1e-12);
  }
}

TEST(MatchStripes, OneStripeOverlappingTwoLaterIsASplitEvenAcrossTheEdge) {
  const auto events = match_stripes({stripe(0.38, 0.03)}, {stripe(0.37, 0.39), stripe(0.0, 0.02)}, 1.0, 0.4);
  EXPECT_EQ(count(events, StripeEvent::Kind::split), 1);
  EXPECT_EQ(count(events, StripeEvent::Kind::merge), 0);
}

TEST(MatchStripes, NewAndVanishedStripesAreBirthsAndDeaths) {
  const auto events = match_stripes({stripe(0.1, 0.12)}, {stripe(0.2, 0.22)}, 1.0, 0.4);
  EXPECT_EQ(count(events, StripeEvent::Kind::birth), 1);
  EXPECT_EQ(count(events, StripeEvent::Kind::death), 1);
}

TEST(OnsetTime, FirstTimeTheCountStaysAtLeastTwo) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<int> c{0, 2, 2, 1, 2, 3, 2, 4, 2};
  EXPECT_EQ(onset_time(t, c, 2, 3), 4.0);  // the run at t = 1 breaks off after two frames
  EXPECT_EQ(onset_time(t, c, 2, 2), 1.0);
  EXPECT_FALSE(onset_time(t, c, 2, 6).has_value());
  EXPECT_EQ(onset_time(t, c, 2, 5), 4.0);
}

}  // namespace
}  // namespace shakebox::analysis
