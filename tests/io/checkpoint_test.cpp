// Checkpoints are refused, never crash the reader, when damaged (issue 17, item 2): a
// checksum over the payload catches flipped bits, and every array length, list offset and
// neighbour index is checked against the particle count whatever the file says.
#include "shakebox/io/checkpoint.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "shakebox/contact/tangential_cundall_strack.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/config.hpp"
#include "shakebox/io/h5md.hpp"
#include "shakebox/io/state_check.hpp"
#include "shakebox/scenario/engine_setup.hpp"
#include "shakebox/scenario/tray/sample_preparation.hpp"
#include "shakebox/sim/simulation.hpp"

using namespace shakebox;
namespace fs = std::filesystem;

namespace {
// 60 spheres in layers (three unless told), moved for a few hundred steps: a neighbour list with entries
// and springs.
// shaking: a [shaking] table's lines, if any.
io::Config small_config(const std::string& tangential = "cundall-strack", int layers = 3,
                        const std::string& shaking = "") {
  return io::parse_config("[system]\nparticles = 60\nbox = [0.02, 0.01, 0.02]\n[contact]\ntangential = \"" + tangential +
                              "\"\n[material]\ntangential_stiffness = 1000.0\n[prepare]\nlayers = " +
                              std::to_string(layers) + "\n" + (shaking.empty() ? "" : "[shaking]\n" + shaking),
                          "small.toml");
}

sim::SimulationState small_state() {
  const auto c = small_config();
  sim::Simulation sim = scenario::make_simulation(scenario::engine_setup(c, 1), scenario::lattice_sample(c));
  (void)sim.advance(300);
  return sim.state();
}

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("shakebox_checkpoint_" + std::to_string(::getpid()) + "_" + name);
}

// The reader's verdict on these bytes: "" when it reads them, else its message.
std::string verdict(const std::string& bytes) {
  const fs::path f = scratch("damaged.bin");
  io::write_text_atomic(f, bytes);
  try {
    (void)io::read_checkpoint(f);
  } catch (const io::SnapshotError& e) {
    fs::remove(f);
    return e.what();
  }
  fs::remove(f);
  return "";
}
}  // namespace

TEST(Checkpoint, RoundTripsAndPassesTheStateCheck) {
  io::Checkpoint cp;
  cp.state = small_state();
  ASSERT_GT(cp.state.list_neighbors.size(), 0u);
  EXPECT_EQ(io::state_problem(cp.state, 1), "");
  const fs::path f = scratch("good.bin");
  io::write_checkpoint(f, cp);
  const auto back = io::read_checkpoint(f);
  EXPECT_EQ(back.state.particles.size(), cp.state.particles.size());
  EXPECT_EQ(back.state.list_neighbors, cp.state.list_neighbors);
  EXPECT_EQ(back.state.history_law, "cundall-strack");
  EXPECT_EQ(back.state.history_entry_bytes, sizeof(contact::TangentialCundallStrack::State));
  EXPECT_EQ(back.state.pair_history, cp.state.pair_history);
  EXPECT_EQ(back.state.wall_history, cp.state.wall_history);
  fs::remove(f);
}

// The springs are the law's State entries: a run stopped, written, read back and continued
// ends bit for bit where the uninterrupted run ends, springs included (1000 steps on).
namespace {
// pair_springs: whether the layers press on each other (a single layer does not).
// dense_floor: whether every sphere touches the floor, plane 0.
void expect_springs_continue_bit_for_bit(int layers, bool pair_springs, bool dense_floor,
                                         const std::string& shaking = "") {
  const auto c = small_config("cundall-strack", layers, shaking);
  const auto engine = scenario::engine_setup(c, 1);
  sim::Simulation whole = scenario::make_simulation(engine, scenario::lattice_sample(c));
  (void)whole.advance(4000);  // the lattice has fallen onto the floor and settles
  io::Checkpoint cp;
  cp.state = whole.state();
  // Springs are stretched, pair and wall, else the test could not see them lost.
  const auto stretched = [](const std::vector<std::byte>& b) {
    return std::any_of(b.begin(), b.end(), [](std::byte x) { return x != std::byte{0}; });
  };
  if (pair_springs) ASSERT_TRUE(stretched(cp.state.pair_history));
  ASSERT_TRUE(stretched(cp.state.wall_history));
  const fs::path f = scratch("springs.bin");
  io::write_checkpoint(f, cp);
  sim::Simulation resumed = scenario::make_simulation(engine, io::read_checkpoint(f).state);
  fs::remove(f);
  // The floor's springs go to the same loop (the two are equal but for round-off, which
  // a shaken layer's bits need not show within the steps below).
  EXPECT_EQ(resumed.dense_spring_planes(), whole.dense_spring_planes());
  if (dense_floor) {
    ASSERT_FALSE(whole.dense_spring_planes().empty());
    EXPECT_TRUE(whole.dense_spring_planes()[0]) << "the floor, plane 0, touched by every sphere";
  }
  (void)whole.advance(1000);
  (void)resumed.advance(1000);
  const auto a = whole.state(), b = resumed.state();
  EXPECT_EQ(a.pair_history, b.pair_history);
  EXPECT_EQ(a.wall_history, b.wall_history);
  EXPECT_EQ(std::memcmp(a.particles.x.data(), b.particles.x.data(), a.particles.x.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.particles.wz.data(), b.particles.wz.data(), a.particles.wz.size() * sizeof(double)), 0);
}
}  // namespace

TEST(Checkpoint, SpringsContinueBitForBit) { expect_springs_continue_bit_for_bit(3, true, false); }

// One layer on a shaken floor: every sphere touches it, and the dense loop takes its
// springs (chosen at each list build from the spheres touching it); a resumed run makes
// the same choice from the saved build's positions.
TEST(Checkpoint, SpringsOfADenseFloorContinueBitForBit) {
  expect_springs_continue_bit_for_bit(1, false, true, "amplitude = 0.002\nangular_frequency = 60.0\n");
}

// A state's springs are never read as another law's: its law and entry size must be the run's.
TEST(Checkpoint, AnotherLawsSpringsAreRefusedNamingTheDifference) {
  const auto good = small_state();
  const auto springs = scenario::engine_setup(small_config(), 1).contacts;
  EXPECT_EQ(sim::history_mismatch(good, springs), "");
  auto other = good;
  other.history_law = "other-spring";
  const std::string law = sim::history_mismatch(other, springs);
  EXPECT_NE(law.find("other-spring"), std::string::npos) << law;
  EXPECT_NE(law.find("cundall-strack"), std::string::npos) << law;
  EXPECT_THROW((void)scenario::make_simulation(scenario::engine_setup(small_config(), 1), other), std::invalid_argument);
  auto wider = good;
  wider.history_entry_bytes = 32;
  const std::string size = sim::history_mismatch(wider, springs);
  EXPECT_NE(size.find("32"), std::string::npos) << size;
  EXPECT_NE(size.find("24"), std::string::npos) << size;
  const auto smooth = scenario::engine_setup(small_config("haff-werner"), 1).contacts;
  const std::string none = sim::history_mismatch(good, smooth);
  EXPECT_NE(none.find("no contact history"), std::string::npos) << none;
}

// Checkpoints written before the history named its law hold Cundall-Strack's springs
// (the only law with history then) in the same bytes: they are read as such.
TEST(Checkpoint, OlderCheckpointsWithoutTheHistorysLawAreRead) {
  io::Checkpoint cp;
  cp.state = small_state();
  const fs::path f = scratch("older.bin");
  io::write_checkpoint(f, cp);
  const std::string current = io::read_text(f);
  // Rewrite the container without the two fields, sealed again with its FNV-1a 64 hash.
  const std::string magic = "shakebox-checkpoint-2\n";
  std::string older = magic;
  for (std::size_t p = magic.size(); p + sizeof(std::uint64_t) < current.size();) {
    std::uint32_t n = 0;
    std::uint64_t b = 0;
    std::memcpy(&n, current.data() + p, sizeof n);
    std::memcpy(&b, current.data() + p + sizeof n + n, sizeof b);
    const std::size_t size = sizeof n + n + sizeof b + b;
    const std::string name = current.substr(p + sizeof n, n);
    if (name != "history_law" && name != "history_entry_bytes") older += current.substr(p, size);
    p += size;
  }
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : older) h = (h ^ ch) * 1099511628211ull;
  older.append(reinterpret_cast<const char*>(&h), sizeof h);
  ASSERT_LT(older.size(), current.size());
  io::write_text_atomic(f, older);
  const auto back = io::read_checkpoint(f);
  fs::remove(f);
  EXPECT_EQ(back.state.history_law, "cundall-strack");
  EXPECT_EQ(back.state.history_entry_bytes, 24u);
  EXPECT_EQ(back.state.pair_history, cp.state.pair_history);
  EXPECT_EQ(sim::history_mismatch(back.state, scenario::engine_setup(small_config(), 1).contacts), "");
}

TEST(Checkpoint, EveryFlippedBitAndCutIsRefused) {
  io::Checkpoint cp;
  cp.state = small_state();
  const fs::path f = scratch("flip.bin");
  io::write_checkpoint(f, cp);
  const std::string good = io::read_text(f);
  fs::remove(f);
  std::mt19937_64 rng(17);
  for (int k = 0; k < 40; ++k) {
    std::string bad = good;
    const std::size_t at = rng() % bad.size();
    bad[at] = static_cast<char>(bad[at] ^ (1u << (rng() % 8)));
    EXPECT_NE(verdict(bad), "") << "bit flip at byte " << at;
  }
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, good.size() / 2, good.size() - 1}) {
    EXPECT_NE(verdict(good.substr(0, cut)), "") << "cut at " << cut;
  }
}

// The damage a checksum cannot see (a file rewritten consistently): the state check.
TEST(Checkpoint, StatesThatDoNotFitTheirParticlesAreNamed) {
  const auto good = small_state();
  const std::size_t n = good.particles.size();
  auto half = good;
  half.particles.vx.resize(n / 2);
  EXPECT_NE(io::state_problem(half, 1).find("vx"), std::string::npos) << io::state_problem(half, 1);
  auto index = good;
  index.list_neighbors.back() = static_cast<std::uint32_t>(n);
  EXPECT_NE(io::state_problem(index, 1).find("list_neighbors"), std::string::npos);
  auto offset = good;
  offset.list_offsets.back() += 5;
  EXPECT_NE(io::state_problem(offset, 1).find("list_offsets"), std::string::npos);
  auto upper = good;
  upper.list_upper_offsets[1] = upper.list_offsets[1] + 1;
  EXPECT_NE(io::state_problem(upper, 1), "");
  auto springs = good;
  springs.pair_history.pop_back();  // a byte short of whole entries
  EXPECT_NE(io::state_problem(springs, 1).find("pair_history"), std::string::npos);
  auto nameless = good;
  nameless.history_law.clear();
  EXPECT_NE(io::state_problem(nameless, 1).find("history_law"), std::string::npos);
  auto nan = good;
  nan.particles.z[3] = std::nan("");
  EXPECT_NE(io::state_problem(nan, 1).find("position"), std::string::npos);
  auto twice = good;
  twice.particles.id[4] = twice.particles.id[5];
  EXPECT_NE(io::state_problem(twice, 1).find("twice"), std::string::npos);
  auto material = good;
  material.particles.material[0] = 3;
  EXPECT_NE(io::state_problem(material, 1).find("material"), std::string::npos);
}
