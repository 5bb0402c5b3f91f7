// The complete state of a Simulation in its own storage order: everything a resumed run
// needs to continue bit for bit as if never stopped (particles, the laws' velocities,
// the neighbour list with its reference positions, contact springs, counters).
#pragma once

#include <cstdint>
#include <vector>

#include "shakebox/contact/tangential_cundall_strack.hpp"
#include "shakebox/core/particles.hpp"
#include "shakebox/sim/phase_timers.hpp"

namespace shakebox::sim {

struct SimulationState {
  core::Particles particles;
  core::ParticleArray<double> law_vx, law_vy, law_vz;
  core::ParticleArray<double> x_ref, y_ref, z_ref;
  std::vector<std::size_t> list_offsets;
  std::vector<std::size_t> list_upper_offsets;  // where each row's upper entries end (VerletList)
  std::vector<std::uint32_t> list_neighbors;
  std::vector<double> list_shift;  // the rebuild criterion's shift c [m] (3 values; none: zero)
  std::vector<contact::TangentialCundallStrack::State> pair_history, wall_history;
  std::int64_t list_builds = 0;
  double start_time = 0.0;
  std::int64_t start_step = 0;
  std::int64_t step = 0;
  bool forces_current = false;
  bool thesis_started = false;
  double max_overlap = 0.0;
  double max_overlap_fraction = 0.0;
  PhaseTimers timers;
};

}  // namespace shakebox::sim
