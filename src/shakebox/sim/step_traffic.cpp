#include "shakebox/sim/step_traffic.hpp"

#include <algorithm>
#include <cstdint>

#include "shakebox/contact/pair_scratch.hpp"

namespace shakebox::sim {

namespace {
// The widths of what the loops stream, from the types they stream.
constexpr double kD = sizeof(double);                // particle arrays
constexpr double kE = sizeof(std::uint32_t);         // list entries, touching lists, candidates
constexpr double kFlag = sizeof(std::uint8_t);       // PairScratch::upper_flags
constexpr double kGap = sizeof(float);               // VerletList::upper_gaps
constexpr double kShare = sizeof(contact::PairShare);
constexpr double kEvaluated = sizeof(contact::PairScratch::Evaluated);
constexpr double kIndex = sizeof(std::size_t);       // bin order, cell and row offsets
constexpr double kMaterial = sizeof(std::int32_t);
constexpr double kId = sizeof(std::int64_t);
// x, y, z, vx, vy, vz, wx, wy, wz, radius: what a law reads of a sphere.
constexpr double kKinematics = 10 * kD;
}  // namespace

std::vector<ArrayUse> step_array_uses(std::size_t history_bytes) {
  const double h = static_cast<double>(history_bytes);
  using P = Per;
  using A = Applies;
  return {
      // Pair pass, laws without history (contact::pair_shares_once).
      // At most: in the step the upper entries' test runs over those that may touch
      // (contact::select_near), a share of the list that grows from the build to the next.
      {"pair pass", "upper.owner, upper.neighbor; upper_flags written (touching_upper)", 2 * kE, kFlag, P::ListPair, A::NoHistory},
      {"pair pass", "x, y, z, radius (touching_upper)", 4 * kD, 0, P::Particle, A::NoHistory},
      {"pair pass", "lower.neighbor, lower.other, upper_flags (touching_lower)", 2 * kE + kFlag, 0, P::ListPair, A::NoHistory},
      {"pair pass", "upper_touching, lower_touching written", 0, 2 * kE, P::TouchingPair, A::NoHistory},
      {"pair pass", "upper_touching, upper.neighbor/entry/other, lower_touching, lower.neighbor; evaluated written", 6 * kE, kEvaluated, P::TouchingPair, A::NoHistory},
      {"pair pass", "evaluated, upper.owner, upper.neighbor; pair_shares written (both spheres')", kEvaluated + 2 * kE, 2 * kShare, P::TouchingPair, A::NoHistory},
      {"pair pass", "x, y, z, v, w, radius, material of the spheres in contact (law)", kKinematics + kMaterial, 0, P::TouchingSphere, A::NoHistory},
      // Pair pass, laws with history (contact::pair_forces: every entry from its own side).
      {"pair pass", "owners_, neighbors_ of both entries (touching_entries)", 4 * kE, 0, P::ListPair, A::History},
      {"pair pass", "x, y, z, radius (touching_entries)", 4 * kD, 0, P::Particle, A::History},
      {"pair pass", "pair_history of both entries (kept or cleared)", 2 * h, 2 * h, P::ListPair, A::History},
      {"pair pass", "touching, owners_, neighbors_ of both entries; touching written", 6 * kE, 2 * kE, P::TouchingPair, A::History},
      {"pair pass", "x, y, z, v, w, radius, material; fx..tz added to", kKinematics + kMaterial + 6 * kD, 6 * kD, P::TouchingSphere, A::History},
      // Chunk pass (sim/step.cpp chunk_pass): shares, walls, update, chunk by chunk.
      {"chunk pass: share sums", "upper/lower touching, entry, owner; pair_shares (add_pair_shares; sums in the chunk's L1 buffer)", 6 * kE + 2 * kShare, 0, P::TouchingPair, A::NoHistory},
      {"chunk pass: walls", "z, radius (the floor's overlap record, wall_overlap_stats with its normal +z)", 2 * kD, 0, P::Particle, A::NoHistory},
      {"chunk pass: walls", "candidate index; x, y, z, v, w, radius, material (plane_contact)", kE + kKinematics + kMaterial, 0, P::WallCandidate, A::Always},
      {"chunk pass: walls", "wall_history; fx..tz added to (plane_contact)", h + 6 * kD, h + 6 * kD, P::WallCandidate, A::History},
      {"chunk pass: update", "x, y, z, vx, vy, vz, wx, wy, wz (read and written)", 9 * kD, 9 * kD, P::Particle, A::Always},
      {"chunk pass: update", "radius, inv_mass, inv_inertia, x_ref, y_ref, z_ref", 6 * kD, 0, P::Particle, A::Always},
      {"chunk pass: update", "fx..tz read and cleared (forces in the particle arrays)", 6 * kD, 6 * kD, P::Particle, A::History},
      {"chunk pass: update", "law_vx, law_vy, law_vz (read by the floor, written)", 3 * kD, 3 * kD, P::Particle, A::Thesis},
      // The list build (sim/list_rebuild.cpp), amortised over the steps between builds.
      {"list build", "x, y, z; the block's cells written and read; order, the block's slots written (LinkCells::count_block, place_block)", 3 * kD + kIndex, 3 * kIndex, P::BuildParticle, A::Always},
      {"list build", "the block's cells and slots; cell_of_particle_, slot_of_particle_ written (index_block)", 2 * kIndex, 2 * kIndex, P::BuildParticle, A::Always},
      {"list build", "cell_of_particle_, slot_of_particle_, order, x, y, z, radius, partner_count; row_end written (collect_rows)", 3 * kIndex + 4 * kD + kE, 2 * kE + kIndex, P::BuildParticle, A::Always},
      {"list build", "rows.neighbors written (collect_rows)", 0, kE, P::BuildPair, A::Always},
      {"list build", "row_end, partner_count twice, row counts; row counts, offsets, lower_next written (count_rows, offset_rows)", 5 * kIndex + 2 * kE, 6 * kIndex, P::BuildParticle, A::Always},
      {"list build", "offsets_, upper_offsets_, lower_next, x, y, z; x_ref, y_ref, z_ref written (place_rows)", 3 * kIndex + 3 * kD, kIndex + 3 * kD, P::BuildParticle, A::Always},
      {"list build", "rows.neighbors; neighbors_, owners_, mirror_ of both entries, upper_ and lower_ halves written (place_rows)", kE, 6 * kE + 8 * kE, P::BuildPair, A::Always},
      {"list build", "upper_offsets_, x, y, z, radius (measure_gaps)", kIndex + 4 * kD, 0, P::BuildParticle, A::NoHistory},
      {"list build", "upper.neighbor; upper_gap_ written (measure_gaps)", kE, kGap, P::BuildPair, A::NoHistory},
      {"list build", "x_ref, y_ref, z_ref, radius (PlaneCandidates::collect)", 4 * kD, 0, P::BuildPlaneParticle, A::Always},
      {"list build", "new_history written; old rows probed (rebuild_carry, one probe per entry)", 2 * (2 * kE + kIndex + h), 2 * h, P::BuildPair, A::History},
      {"list build", "18 particle arrays, id, material, order per array (Particles::permute)", 18 * kD + kId + kMaterial + 20 * kIndex, 18 * kD + kId + kMaterial, P::SortParticle, A::Always},
      // Once per call of advance: the closing forces of last_forces and the first step's
      // update, which read the particles' force arrays instead of a chunk buffer.
      {"call end", "v, w, fx..tz, inv_mass, inv_inertia; v, w written (closing kick)", 14 * kD, 6 * kD, P::CallParticle, A::Always},
      {"call end", "fx..tz twice, x..wz, radius, x, y, z, radius (shares, floor, overlap record); fx..tz written twice", 12 * kD + kKinematics + 4 * kD, 12 * kD, P::CallParticle, A::NoHistory},
      {"call end", "fx..tz read and cleared by the first step's update", 6 * kD, 6 * kD, P::CallParticle, A::NoHistory},
  };
}

bool applies(const ArrayUse& use, const StepShape& s) noexcept {
  const bool history = s.history_bytes > 0;
  switch (use.applies) {
    case Applies::Always: return true;
    case Applies::NoHistory: return !history;
    case Applies::History: return history;
    case Applies::Thesis: return s.thesis_scheme;
  }
  return false;
}

double units_per_particle_step(Per per, const StepShape& s) noexcept {
  if (!(s.particles > 0.0)) return 0.0;
  const double builds = s.steps_per_build > 0.0 ? 1.0 / s.steps_per_build : 0.0;
  switch (per) {
    case Per::Particle: return 1.0;
    case Per::TouchingSphere: return std::min(1.0, 2.0 * s.touching_pairs / s.particles);
    case Per::ListPair: return s.list_pairs / s.particles;
    case Per::TouchingPair: return s.touching_pairs / s.particles;
    case Per::WallCandidate: return s.wall_candidates / s.particles;
    case Per::BuildParticle: return builds;
    case Per::BuildPair: return builds * s.list_pairs / s.particles;
    case Per::BuildPlaneParticle: return builds * s.side_walls;
    case Per::SortParticle: return s.builds_per_sort > 0.0 ? builds / s.builds_per_sort : 0.0;
    case Per::CallParticle: return s.steps_per_call > 0.0 ? 1.0 / s.steps_per_call : 0.0;
  }
  return 0.0;
}

StepTraffic step_traffic(const StepShape& s) {
  StepTraffic t;
  for (const ArrayUse& use : step_array_uses(s.history_bytes)) {
    if (!applies(use, s)) continue;
    const double units = units_per_particle_step(use.per, s);
    if (t.phases.empty() || t.phases.back().phase != use.phase) t.phases.push_back({use.phase});
    t.phases.back().read += units * use.read;
    t.phases.back().written += units * use.written;
  }
  for (const PhaseBytes& p : t.phases) t.bytes += p.read + p.written;
  t.pairs_per_particle = units_per_particle_step(Per::ListPair, s);
  t.touching_per_particle = units_per_particle_step(Per::TouchingPair, s);
  t.flops = FlopCounts::kParticle + FlopCounts::kListPair * t.pairs_per_particle +
            FlopCounts::kTouchingPair * t.touching_per_particle +
            FlopCounts::kWallCandidate * units_per_particle_step(Per::WallCandidate, s);
  t.sqrt_div = FlopCounts::kParticleSqrtDiv + FlopCounts::kTouchingPairSqrtDiv * t.touching_per_particle;
  return t;
}

}  // namespace shakebox::sim
