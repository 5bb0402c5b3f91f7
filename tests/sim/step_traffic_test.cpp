// The bytes a step moves (sim/step_traffic.hpp) against a count by hand of the loops in
// contact/pair_kernel.*, integrate/update_pass.hpp and the list build, for a system small
// enough to count: 4 spheres, 3 list pairs, 1 pair in contact, no side wall.
#include <gtest/gtest.h>

#include "shakebox/io/config.hpp"
#include "shakebox/scenario/engine_setup.hpp"
#include "shakebox/sim/step_traffic.hpp"

using namespace shakebox;

namespace {
sim::StepShape tiny() {
  sim::StepShape s;
  s.particles = 4;
  s.list_pairs = 3;
  s.touching_pairs = 1;
  s.steps_per_build = 0;  // no build
  s.steps_per_call = 0;   // calls not counted
  return s;
}
}  // namespace

TEST(StepTraffic, TinySystemMatchesACountByHand) {
  // Bytes of the whole system per step, loop by loop (double 8, entry 4, flag 1).
  const double contact_tests = 3 * (4 + 4 + 1)   // touching_upper: upper.owner, upper.neighbor, flag written
                               + 3 * (4 + 4 + 1)  // touching_lower: lower.neighbor, lower.other, flag read
                               + 4 * 4 * 8;       // x, y, z, radius of every sphere
  const double touching = 1 * (2 * 4)              // upper_touching, lower_touching written
                          + 1 * (6 * 4 + 12)       // the evaluated list: six entry fields read, one Evaluated written
                          + 1 * (12 + 2 * 4 + 2 * 48)  // the law: Evaluated, owner, neighbor; two PairShares written
                          + 2 * (10 * 8 + 4);      // both spheres' kinematics and material
  const double share_sums = 1 * (6 * 4 + 2 * 48);  // both entries' touching, entry, owner; both shares read
  const double floor_record = 4 * 2 * 8;           // z, radius (a floor facing +z)
  const double update = 4 * (9 * 8 * 2 + 6 * 8);   // x..wz read and written; radius, masses, x_ref.. read
  const double by_hand = contact_tests + touching + share_sums + floor_record + update;
  EXPECT_EQ(by_hand, 1462.0);
  const sim::StepTraffic t = sim::step_traffic(tiny());
  EXPECT_DOUBLE_EQ(t.bytes, by_hand / 4);
  EXPECT_DOUBLE_EQ(t.pairs_per_particle, 0.75);
  EXPECT_DOUBLE_EQ(t.touching_per_particle, 0.25);
  double phases = 0.0;
  for (const auto& p : t.phases) phases += p.read + p.written;
  EXPECT_DOUBLE_EQ(phases, t.bytes);
}

TEST(StepTraffic, ListBuildIsAmortisedOverItsInterval) {
  sim::StepShape s = tiny();
  s.steps_per_build = 10;
  s.builds_per_sort = 0;  // no sort
  // Per particle: binning 32 read 24 written; index_block 16 + 16; collect_rows 60 + 16;
  // count_rows and offset_rows 48 + 48; place_rows 48 + 32; measure_gaps 40. Per pair:
  // collect_rows 4, place_rows 4 + 56, measure_gaps 4 + 4.
  const double per_build = 4 * (56 + 32 + 76 + 96 + 80 + 40) + 3 * (4 + 60 + 8);
  EXPECT_NEAR(sim::step_traffic(s).bytes - sim::step_traffic(tiny()).bytes, per_build / 10 / 4, 1e-12);
}

TEST(StepTraffic, ThesisSchemeStreamsTheLawsVelocity) {
  sim::StepShape s = tiny();
  s.thesis_scheme = true;
  EXPECT_DOUBLE_EQ(sim::step_traffic(s).bytes - sim::step_traffic(tiny()).bytes, 3 * 8 * 2);
}

TEST(StepTraffic, HistoryStreamsSpringsAndForceArrays) {
  sim::StepShape s = tiny();
  s.history_bytes = 24;  // Cundall-Strack: one Vec3
  const sim::StepTraffic t = sim::step_traffic(s);
  // Per list pair both entries' owner and neighbor and springs; per sphere the force
  // arrays twice (pair pass and update) instead of the chunk buffer.
  const double by_hand = 3 * (4 * 4 + 2 * 24 * 2) + 4 * 4 * 8 + 1 * (6 * 4 + 2 * 4) +
                         2 * (10 * 8 + 4 + 6 * 8 * 2) + 4 * (9 * 8 * 2 + 6 * 8 + 6 * 8 * 2);
  EXPECT_DOUBLE_EQ(t.bytes, by_hand / 4);
}

TEST(StepTraffic, ShapeCountsTheListAndTheContactsOfTheState) {
  // Three spheres in a row on a periodic floor: A and B overlap, B and C are 0.1 mm apart
  // (within the 0.25 mm skin), A and C 2 mm apart (beyond it).
  const auto c = io::parse_config(R"(
[system]
box = [0.02, 0.02, 0.01]
periodic = ["x", "y"]
[[particle]]
position = [0.0100, 0.01, 0.0005]
radius = 0.0005
[[particle]]
position = [0.0109, 0.01, 0.0005]
radius = 0.0005
[[particle]]
position = [0.0120, 0.01, 0.0005]
radius = 0.0005
)", "three");
  const sim::Simulation sim = scenario::make_simulation(
      scenario::engine_setup(c, 1), scenario::particles_from_snapshot(scenario::explicit_particles(c), c.material.density));
  const sim::StepShape s = sim.step_shape();
  EXPECT_EQ(s.particles, 3.0);
  EXPECT_EQ(s.list_pairs, 2.0);
  EXPECT_EQ(s.touching_pairs, 1.0);
  EXPECT_EQ(s.side_walls, 0.0);
  EXPECT_EQ(s.history_bytes, 0u);
}
