// Bytes a time step moves and flops it does, per particle-step, counted from the code:
// which arrays each phase of the step (sim/step.cpp) reads and writes, per particle, per
// list pair and per touching pair, times their widths. One table (step_array_uses), one
// formula (step_traffic): `shakebox bench` reports them for its state, docs/performance.md
// prints the table.
//
// The model: every loop streams each array it names once. A partner's data gathered
// through the list comes from lines the same loop loads for that partner's own row (the
// spheres are sorted by cell), so per-particle arrays count once per particle and loop,
// per-entry arrays once per entry. Whatever a loop keeps in L1 by design (a chunk's force
// buffer, 6 x 256 doubles) is not counted. Written arrays are all read in the same loop
// or overwritten whole, so no separate read-for-ownership is added. The result is the
// traffic between the core and the cache level that holds the state: at 4000 spheres
// (~0.8 MB with the list) L2 on a core with 1 MiB, L3 on one with 512 KiB.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace shakebox::sim {

// What the counts are multiplied by.
enum class Per {
  Particle,          // every particle, every step
  TouchingSphere,    // spheres with a contact: min(1, 2 x touching pairs / particles)
  ListPair,          // every pair of the Verlet list (one upper and one lower entry)
  TouchingPair,      // pairs in contact
  WallCandidate,     // spheres listed near a side wall, per wall
  BuildParticle,     // every particle, once per list build
  BuildPair,         // every list pair, once per list build
  BuildPlaneParticle,  // every particle and side wall, once per list build
  SortParticle,      // every particle, once per spatial sort (every sort_every-th build)
  CallParticle,      // every particle, once per call of Simulation::advance
};

// Which steps a row belongs to: laws without contact history (the default Haff-Werner
// law) or with it (a spring per entry), and the thesis' scheme (the laws' velocity).
enum class Applies { Always, NoHistory, History, Thesis };

struct ArrayUse {
  std::string_view phase;
  std::string_view arrays;  // names as in the code
  double read;              // bytes per unit
  double written;           // bytes per unit
  Per per;
  Applies applies;
};

// The rows for a law whose per-pair state takes history_bytes (0: none).
[[nodiscard]] std::vector<ArrayUse> step_array_uses(std::size_t history_bytes);

// The state the counts are taken from.
struct StepShape {
  double particles = 0.0;
  double list_pairs = 0.0;       // list entries / 2
  double touching_pairs = 0.0;   // pairs in contact
  double wall_candidates = 0.0;  // summed over the side walls
  double side_walls = 0.0;       // planes visited through candidates
  double steps_per_build = 0.0;  // measured; 0 or less: no build in the steps
  double builds_per_sort = 20.0; // Settings::sort_every (0: never)
  double steps_per_call = 2000.0;
  std::size_t history_bytes = 0;  // sizeof(Law::State) for a law with history
  bool thesis_scheme = false;
};

struct PhaseBytes {
  std::string_view phase;
  double read = 0.0, written = 0.0;  // bytes per particle-step
};

struct StepTraffic {
  std::vector<PhaseBytes> phases;  // in the order of the step
  double bytes = 0.0;              // read + written, per particle-step
  // Estimates (counted from the kernels' arithmetic, fused multiply-add as two flops):
  // adds, multiplies, compares, roundings; square roots and divisions apart (their
  // latency, not their count, is what they cost).
  double flops = 0.0;
  double sqrt_div = 0.0;
  // Per unit, for the report.
  double pairs_per_particle = 0.0;     // list pairs
  double touching_per_particle = 0.0;  // touching pairs
};

// Whether a row belongs to the steps of this state.
[[nodiscard]] bool applies(const ArrayUse& use, const StepShape& s) noexcept;

// How many of `per` a particle-step holds.
[[nodiscard]] double units_per_particle_step(Per per, const StepShape& s) noexcept;

[[nodiscard]] StepTraffic step_traffic(const StepShape& s);

// The flop estimates per unit: a list pair's contact test; a touching pair's geometry and
// law (Hertz, Haff-Werner, Brilliantov-Poschel); a particle's floor contact (~75 with the
// floor's normal as a type, contact::UnitZ; ~115 with a general normal), kick, drift,
// wrap, list bounds and the floor's overlap record (~4 with its normal as a type; its
// division only where a sphere may set a record, rarely after a call's first step); a
// side-wall candidate's height test.
struct FlopCounts {
  static constexpr double kListPair = 15, kTouchingPair = 157, kParticle = 145, kWallCandidate = 10;
  static constexpr double kTouchingPairSqrtDiv = 12, kParticleSqrtDiv = 6;
};

}  // namespace shakebox::sim
