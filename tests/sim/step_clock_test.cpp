// A run whose time step changes along the way: the clock's pieces meet where the one
// before left the time, changes fall on the nearest step, and a sphere in free flight
// across a change of step lands where the parabola puts it (velocity Verlet is exact for a
// constant force), at the time the clock gives.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shakebox/io/config.hpp"
#include "shakebox/scenario/engine_setup.hpp"
#include "shakebox/sim/step_clock.hpp"

using namespace shakebox;
using sim::StepClock;

TEST(StepClock, OneStepThroughoutIsStepTimesDt) {
  const StepClock clock(1e-5, {});
  ASSERT_EQ(clock.pieces().size(), 1u);
  EXPECT_EQ(clock.time_at(12345), 12345 * 1e-5);
  EXPECT_EQ(clock.step_at(0.5), 50000);
  EXPECT_EQ(clock.next_change_after(0), std::numeric_limits<std::int64_t>::max());
}

TEST(StepClock, PiecesMeetWhereTheOneBeforeLeftTheTime) {
  // 0.01 s is 1000.4 steps of 1e-5 s: the change falls on step 1000, at its time.
  const StepClock clock(1e-5, {{0.0, 1e-5}, {0.010004, 3e-5}, {0.02, 3e-5}, {0.05, 2e-5}});
  ASSERT_EQ(clock.pieces().size(), 3u);
  const auto& p = clock.pieces();
  EXPECT_EQ(p[1].first_step, 1000);
  EXPECT_EQ(p[1].start_time, 1000 * 1e-5);
  EXPECT_EQ(p[1].timestep, 3e-5);
  // 0.05 s from 0.01 at 3e-5: 1333.33 steps, so step 2333.
  EXPECT_EQ(p[2].first_step, 2333);
  EXPECT_EQ(p[2].start_time, p[1].start_time + 1333 * 3e-5);
  for (std::int64_t s : {0, 999, 1000, 1001, 2332, 2333, 9000}) {
    EXPECT_EQ(clock.step_at(clock.time_at(s)), s) << s;
    EXPECT_LT(clock.time_at(s), clock.time_at(s + 1));
  }
  EXPECT_EQ(clock.piece_at(999).timestep, 1e-5);
  EXPECT_EQ(clock.piece_at(1000).timestep, 3e-5);
  EXPECT_EQ(clock.next_change_after(0), 1000);
  EXPECT_EQ(clock.next_change_after(1000), 2333);
}

TEST(StepClock, RefusesANonPositiveStep) {
  EXPECT_THROW(StepClock(0.0, {}), std::invalid_argument);
  EXPECT_THROW(StepClock(1e-5, {{0.1, -1e-5}}), std::invalid_argument);
}

TEST(StepClock, FreeFlightAcrossAChangeOfStepFollowsTheParabola) {
  const auto c = io::parse_config(R"(
[system]
box = [0.02, 0.02, 1.0]
periodic = ["x", "y"]
[shaking]
amplitude = 0.0
[run]
timestep = 1.0e-4
[[particle]]
position = [0.01, 0.01, 0.5]
velocity = [0.0, 0.0, 1.0]
radius = 0.0005
)", "flight");
  sim::Simulation sim = scenario::make_simulation(scenario::engine_setup(c, 1),
                                                  scenario::particles_from_snapshot(scenario::explicit_particles(c), c.material.density));
  const StepClock clock(1e-4, {{0.0123, 3.7e-4}});
  ASSERT_EQ(sim.advance(clock.next_change_after(0)), sim::Health::Ok);
  sim.change_timestep(clock.piece_at(sim.step()).timestep);
  EXPECT_EQ(sim.time(), clock.time_at(sim.step()));
  ASSERT_EQ(sim.advance(1000), sim::Health::Ok);
  const double t = sim.time();
  EXPECT_EQ(t, clock.time_at(sim.step()));
  const auto s = sim.snapshot();
  // Round-off of ~1100 steps on values of order 1: a few 1e-13.
  EXPECT_NEAR(s.z[0], 0.5 + t - 5.0 * t * t, 1e-11);
  EXPECT_NEAR(s.vz[0], 1.0 - 10.0 * t, 1e-11);
}
