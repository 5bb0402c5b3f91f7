// Plane candidates: which spheres a wall is visited for between list builds, and when the
// displacements since the build force a new list.
#include "shakebox/boundary/plane_candidates.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace shakebox;

namespace {
boundary::Plane side_wall_y0() {
  boundary::Plane p;
  p.name = "wall_y0";
  p.origin = {0.0, 0.0, 0.0};
  p.normal = {0.0, 1.0, 0.0};
  p.motion = boundary::Motion::sinusoidal({1.0, 0.0, 0.0}, 0.025, 20.0, 0.0);
  return p;
}
}  // namespace

TEST(PlaneCandidates, BoundedMotionIsTrackedMotionWithoutBoundIsNot) {
  EXPECT_TRUE(boundary::PlaneCandidates::can_track(side_wall_y0()));
  boundary::Plane fixed = side_wall_y0();
  fixed.motion = {};
  EXPECT_TRUE(boundary::PlaneCandidates::can_track(fixed));
  boundary::Plane pusher = side_wall_y0();
  pusher.motion = boundary::Motion::linear({0.0, 1.0, 0.0}, 0.1);  // a block pushing along y
  EXPECT_FALSE(boundary::PlaneCandidates::can_track(pusher));
  boundary::Plane end_wall = side_wall_y0();
  end_wall.normal = {1.0, 0.0, 0.0};  // a closed tray's wall at x = 0, shaken along x
  EXPECT_TRUE(boundary::PlaneCandidates::can_track(end_wall));
}

TEST(PlaneCandidates, SpheresWithinRadiusPlusSkinOfTheWall) {
  const double skin = 1e-4, r = 5e-4;
  // Heights above the wall y = 0: touching, within the skin, just outside, far.
  const std::vector<double> x{0.0, 0.01, 0.02, 0.03}, y{4e-4, r + 0.9 * skin, r + 1.1 * skin, 0.01},
      z(4, r), radius(4, r);
  const boundary::Plane wall = side_wall_y0();
  boundary::PlaneCandidates c;
  c.build(&wall, 1, {true}, x.data(), y.data(), z.data(), radius.data(), 4, skin, 0.0);
  ASSERT_TRUE(c.tracked(0));
  EXPECT_EQ(c.of(0), (std::vector<std::uint32_t>{0, 1}));

  boundary::PlaneCandidates untracked;
  untracked.build(&wall, 1, {false}, x.data(), y.data(), z.data(), radius.data(), 4, skin, 0.0);
  EXPECT_FALSE(untracked.tracked(0));
  EXPECT_TRUE(untracked.of(0).empty());
}

TEST(PlaneCandidates, ExhaustedOnlyByDisplacementAlongATrackedNormal) {
  const double skin = 1e-4, r = 5e-4;
  const std::vector<double> x{0.0}, y{0.01}, z{r}, radius{r};
  const boundary::Plane wall = side_wall_y0();
  boundary::PlaneCandidates c;
  c.build(&wall, 1, {true}, x.data(), y.data(), z.data(), radius.data(), 1, skin, 0.0);
  neighbor::DisplacementBounds moved;
  EXPECT_FALSE(c.exhausted(moved, &wall, 0.0));  // nothing moved
  moved.include(5e-3, 0.0, 3e-3);    // far along x and z: the wall's height is unchanged
  EXPECT_FALSE(c.exhausted(moved, &wall, 0.0));
  moved.include(0.0, -0.99 * skin, 0.0);
  EXPECT_FALSE(c.exhausted(moved, &wall, 0.0));
  moved.include(0.0, -skin, 0.0);  // a sphere may now have come within R of the wall
  EXPECT_TRUE(c.exhausted(moved, &wall, 0.0));
}

// An end wall shaken along its own normal: candidates by the height above the wall where
// it stands at the build; the list is used up once a sphere may have gained skin on the
// wall, i.e. by its displacement less the wall's, so spheres riding with the tray keep it.
TEST(PlaneCandidates, AWallShakenAlongItsNormalCountsItsOwnDisplacement) {
  const double skin = 1e-4, r = 5e-4, amplitude = 0.01, omega = 20.0;
  boundary::Plane wall;
  wall.normal = {1.0, 0.0, 0.0};
  wall.motion = boundary::Motion::sinusoidal({1.0, 0.0, 0.0}, amplitude, omega, 0.0);
  const double t0 = 0.0, t1 = 0.02;
  const double x0 = wall.motion.displacement(t0), x1 = wall.motion.displacement(t1);
  ASSERT_GT(std::fabs(x1 - x0), 10.0 * skin);
  // Heights above the wall at t0: within the skin, just outside it.
  const std::vector<double> x{x0 + r + 0.9 * skin, x0 + r + 1.1 * skin}, y(2, 0.01), z(2, r), radius(2, r);
  boundary::PlaneCandidates c;
  c.build(&wall, 1, {true}, x.data(), y.data(), z.data(), radius.data(), 2, skin, t0);
  EXPECT_EQ(c.of(0), (std::vector<std::uint32_t>{0}));
  neighbor::DisplacementBounds moved;
  moved.include(x1 - x0, 0.0, 0.0);  // the spheres went with the wall
  EXPECT_FALSE(c.exhausted(moved, &wall, t1));
  moved.include(x1 - x0 - 0.99 * skin, 0.0, 0.0);  // one fell behind by less than the skin
  EXPECT_FALSE(c.exhausted(moved, &wall, t1));
  moved.include(x1 - x0 - 1.001 * skin, 0.0, 0.0);  // sphere 1 may now touch the wall
  EXPECT_TRUE(c.exhausted(moved, &wall, t1));
  // Spheres at rest while the wall moved by more than the skin: used up.
  neighbor::DisplacementBounds still;
  still.include(0.0, 0.0, 0.0);
  EXPECT_TRUE(c.exhausted(still, &wall, t1));
  EXPECT_FALSE(c.exhausted(still, &wall, t0));
}

// Threads find the candidates in blocks (collect, then gather in block order): any split,
// with the blocks collected in any order, gives build()'s lists, ascending.
TEST(PlaneCandidates, CollectedInBlocksAreTheWholeCandidatesForAnySplit) {
  const double skin = 2e-4, r = 5e-4;
  const std::size_t n = 2001;
  std::vector<double> x(n), y(n), z(n, r), radius(n, r);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = std::fmod(0.6180339887 * static_cast<double>(i), 1.0) * 0.02;
    y[i] = std::fmod(0.7548776662 * static_cast<double>(i), 1.0) * 0.01;
  }
  boundary::Plane end_wall = side_wall_y0();
  end_wall.normal = {1.0, 0.0, 0.0};  // shaken along its normal: its shift at t counts
  boundary::Plane far_wall = side_wall_y0();
  far_wall.origin = {0.0, 0.01, 0.0};
  far_wall.normal = {0.0, -1.0, 0.0};
  const std::vector<boundary::Plane> planes{side_wall_y0(), end_wall, far_wall};
  const std::vector<bool> tracked{true, true, false};
  const double t = 0.013;  // the end wall 1.3 cm along its normal
  boundary::PlaneCandidates whole;
  whole.build(planes.data(), planes.size(), tracked, x.data(), y.data(), z.data(), radius.data(), n, skin, t);
  ASSERT_GT(whole.of(0).size(), 10u);
  ASSERT_GT(whole.of(1).size(), 10u);
  const std::vector<std::vector<std::size_t>> splits = {{0, n}, {0, 1, 1000, 1001, n}, {0, 0, 77, n}};
  for (const auto& split : splits) {
    std::vector<boundary::CandidateBlock> blocks(split.size() - 1);
    for (std::size_t b = blocks.size(); b-- > 0;) {
      boundary::PlaneCandidates::collect(planes.data(), planes.size(), tracked, x.data(), y.data(), z.data(),
                                         radius.data(), split[b], split[b + 1], skin, t, blocks[b]);
    }
    std::vector<const boundary::CandidateBlock*> in_order;
    for (const auto& b : blocks) in_order.push_back(&b);
    boundary::PlaneCandidates parts;
    parts.gather(planes.data(), planes.size(), tracked, in_order, skin, t);
    for (std::size_t w = 0; w < planes.size(); ++w) {
      EXPECT_EQ(parts.tracked(w), whole.tracked(w)) << w;
      EXPECT_EQ(parts.of(w), whole.of(w)) << "plane " << w << ", " << blocks.size() << " blocks";
    }
  }
}
