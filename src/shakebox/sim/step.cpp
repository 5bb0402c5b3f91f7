// The time step of thesis 3.5.1, for one concrete law: the pair pass, then the chunk pass
// (wall contacts, kick and drift fused chunk by chunk, since each needs the particle
// alone), then the blocks' balance and, when the skin is used up, the list rebuild. All
// threads run the whole loop inside one parallel region; the step's own barrier
// (spin_barrier.hpp) separates the phases that read what another thread writes.
// The phases are always inlined: they compile as the one loop they are, so that GCC's
// floating-point contraction (a*b + c fused under its default -ffp-contract=fast, across
// inlined calls) and with it every result is the same as with the loop written out.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "shakebox/boundary/wall_kernel.hpp"
#include "shakebox/contact/pair_kernel.hpp"
#include "shakebox/integrate/kick_drift.hpp"
#include "shakebox/sim/block_balance.hpp"
#include "shakebox/sim/simulation.hpp"

namespace shakebox::sim {

namespace {
// Kick and drift of step s. The laws' velocities are read at every step: a sorting
// rebuild swaps their storage.
integrate::KickDrift kick_drift_of(const StepPlan& plan, const Settings& settings, core::ParticleArray<double>& law_vx,
                                   core::ParticleArray<double>& law_vy, core::ParticleArray<double>& law_vz,
                                   std::int64_t s) noexcept {
  integrate::KickDrift kd;
  kd.timestep = plan.dt;
  kd.gravity = settings.gravity;
  kd.confine_to_floor = settings.confine_to_floor;
  kd.clear_forces = true;
  if (plan.verlet) {
    kd.kick_translation = s == 0 ? 0.5 : 1.0;
    kd.kick_rotation = kd.kick_translation;
  } else {
    // Eq. 3.26 started by the backward Euler step moves first with v_0 itself.
    kd.kick_translation = (plan.thesis_first && s == 0) ? 0.0 : 1.0;
    kd.kick_rotation = 1.0;
    kd.law_vx = law_vx.data();
    kd.law_vy = law_vy.data();
    kd.law_vz = law_vz.data();
  }
  return kd;
}

}  // namespace

template <class Law>
void Simulation::run_steps(LawTables<Law>& laws, std::int64_t steps) {
  if (!forces_current_) first_forces(laws);
  if (steps <= 0) return;
  const StepPlan plan = plan_steps(steps, Law::has_history);
#pragma omp parallel num_threads(plan.threads)
  {
    Block b = begin_block(plan);
    for (std::int64_t s = 0; s < steps; ++s) {
      const StepFlags f = plan.flags(s, b.balancing);
      if (s > 0) {
        pair_pass(laws, b, f);
        step_barrier_.wait();  // pairs read the neighbours' positions, which the chunk pass moves
      }
      chunk_pass(laws, b, plan, f);
      balance_blocks(b, f);
      const double next_time = plan.time_of(s + 1);
      if (list_used_up(b, next_time)) rebuild_in_blocks(b, next_time);
    }
    last_forces(laws, b, plan);
  }
  end_steps(plan);
}

Health Simulation::advance(std::int64_t steps) {
  std::visit([&](auto& laws) { run_steps(laws, steps); }, laws_);
  return check_health();
}

template <class Law>
[[gnu::always_inline]] inline void Simulation::first_forces(LawTables<Law>& laws) {
  const std::size_t n = p_.size();
  if (slots_.empty()) slots_.resize(1);
  PhaseClock clock;
  pair_phase(laws, 0, n, slots_[0], overlaps_);
  clock.lap(timers_.pairs);
  place_planes(time(), 0, n, slots_[0].planes_at);
  wall_phase(laws, slots_[0].planes_at, 0, n, overlaps_, force_view());
  clock.lap(timers_.walls);
  forces_current_ = true;
}

[[gnu::always_inline]] inline StepPlan Simulation::plan_steps(std::int64_t steps, bool has_history) {
  StepPlan plan;
  plan.steps = steps;
  plan.step0 = step_;
  plan.start_time = start_time_;
  plan.start_step = start_step_;
  plan.dt = settings_.timestep;
  plan.verlet = settings_.scheme == integrate::Scheme::VelocityVerlet;
  plan.thesis_first = !plan.verlet && !thesis_started_;
  plan.threads = settings_.threads;
  plan.has_history = has_history;
  plan.balance_every = settings_.balance_every;
  for (std::size_t w = 0; w < planes_.size() && plan.update_plane < 0; ++w) {
    if (boundary::takes_dense_loop(planes_[w], has_history, particle_material_count_) &&
        boundary::faces_up(planes_[w])) {
      plan.update_plane = static_cast<std::ptrdiff_t>(w);
    }
  }
  if (slots_.size() < static_cast<std::size_t>(plan.threads)) slots_.resize(static_cast<std::size_t>(plan.threads));
  for (auto& slot : slots_) slot.overlaps = {};
  return plan;
}

[[gnu::always_inline]] inline Simulation::Block Simulation::begin_block(const StepPlan& plan) {
  const int tid = omp_get_thread_num();
  const int team = omp_get_num_threads();
  ThreadSlot& slot = slots_[static_cast<std::size_t>(tid)];
  // Each thread holds the split and computes each new one from the same times.
  const auto nt = static_cast<std::size_t>(team);
  const std::size_t n = p_.size();
  slot.split.resize(nt + 1);
  slot.busy_of.resize(nt);
  if (split_.size() == nt + 1 && split_.back() == n) std::copy(split_.begin(), split_.end(), slot.split.begin());
  else even_blocks(slot.split, n);
  // Thread 0's timers live in its slot: written at every lap, they would share a cache
  // line with what the other threads read from the calling thread's stack.
  slot.timing = {};
  std::copy(std::begin(list_shift_), std::end(list_shift_), slot.moved.shift);
  // The step's own barrier and the blocks' parts of a list build, set up once per call
  // behind OpenMP's.
  if (tid == 0) {
    step_barrier_.reset(team);
    use_blocks(team);
  }
#pragma omp barrier
  const auto t = static_cast<std::size_t>(tid);
  return Block{tid, team, slot, slot.split[t], slot.split[t + 1], team > 1 && plan.balance_every > 0, PhaseClock{},
               contact::ListReach{}};
}

template <class Law>
[[gnu::always_inline]] inline void Simulation::pair_pass(LawTables<Law>& laws, Block& b, const StepFlags& f) {
  const BusyClock clock(f.timed);
  pair_phase(laws, b.first, b.last, b.slot, b.slot.overlaps, true, f.chunk_forces, b.reach);
  clock.add_to(b.slot.busy);
  b.lap(b.slot.timing.phases.pairs);
}

template <class Law>
[[gnu::always_inline]] inline void Simulation::chunk_pass(LawTables<Law>& laws, Block& b, const StepPlan& plan, const StepFlags& f) {
  ThreadSlot& slot = b.slot;
  integrate::KickDrift kd = kick_drift_of(plan, settings_, law_vx_, law_vy_, law_vz_, f.s);
  if (f.s > 0) place_planes(f.time, b.first, b.last, slot.planes_at);
  // Each chunk's planes: the block's, with candidates narrowed chunk by chunk.
  slot.chunk_planes_at = slot.planes_at;
  for (auto& at : slot.chunk_planes_at) at.candidates_end = at.candidates;
  boundary::DenseWallContact<Law, contact::UnitZ> floor{};
  if (f.floor_in_update) {
    const auto up = static_cast<std::size_t>(plan.update_plane);
    slot.chunk_planes_at[up].forces_in_update_pass = true;
    floor = boundary::floor_contact(laws.wall[static_cast<std::size_t>(planes_[up].material)], slot.planes_at[up],
                                    plan.dt);
  }
  slot.moved.reset();  // the list's validity depends on where particles are now, not were
  auto chunk_lap = [&](double& total) { if (f.sampled) b.lap(total); };
  const BusyClock clock(f.timed);
  for (std::size_t c0 = b.first; c0 < b.last; c0 += kFusedChunk) {
    const std::size_t c1 = std::min(c0 + kFusedChunk, b.last);
    if (f.s > 0) {
      for (std::size_t w = 0; w < planes_.size(); ++w) {
        boundary::advance_chunk(slot.chunk_planes_at[w], slot.planes_at[w], c1);
      }
      if (f.chunk_forces) {
        kd.forces = slot.chunk_force_view(c0);
        contact::add_pair_shares(list_, pair_shares_.data(), slot.pairs, c0, c1, kd.forces);
        chunk_lap(slot.timing.sampled.pairs);
      }
      wall_phase(laws, slot.chunk_planes_at, c0, c1, slot.overlaps, f.chunk_forces ? kd.forces : force_view());
      chunk_lap(slot.timing.sampled.walls);
    }
    if constexpr (!Law::has_history) {
      if (f.floor_in_update) {
        integrate::kick_drift(p_, kd, c0, c1, box_, x_ref_.data(), y_ref_.data(), z_ref_.data(), slot.moved, floor);
      }
    }
    if (!f.floor_in_update) {
      integrate::kick_drift(p_, kd, c0, c1, box_, x_ref_.data(), y_ref_.data(), z_ref_.data(), slot.moved);
    }
    chunk_lap(slot.timing.sampled.integration);
  }
  if (!f.sampled) b.lap(slot.timing.unsplit);
  clock.add_to(slot.busy);
}

[[gnu::always_inline]] inline void Simulation::balance_blocks(Block& b, const StepFlags& f) {
  ThreadSlot& slot = b.slot;
  if (f.balance_now) {
    // Read by the others after the barrier, written again only a window later.
    slot.busy_published = slot.busy;
    slot.busy = 0.0;
  }
  step_barrier_.wait();
  if (!f.balance_now) return;
  for (std::size_t t = 0; t < slot.busy_of.size(); ++t) slot.busy_of[t] = slots_[t].busy_published;
  rebalance(slot.split, slot.busy_of);
  b.first = slot.split[static_cast<std::size_t>(b.tid)];
  b.last = slot.split[static_cast<std::size_t>(b.tid) + 1];
}

[[gnu::always_inline]] inline bool Simulation::list_used_up(Block& b, double next_time) {
  neighbor::DisplacementBounds all;
  for (int t = 0; t < b.team; ++t) all.merge(slots_[static_cast<std::size_t>(t)].moved);
  // Every thread decides alike and keeps the shift for its own next pass (merge reads the
  // other fields only); a new list starts from zero displacement.
  const double relative_squared = all.relative_squared();
  const bool used_up = relative_squared >= settings_.skin * settings_.skin ||
                       plane_candidates_.exhausted(all, planes_.data(), next_time);
  all.centre(b.slot.moved.shift);
  b.reach = list_reach(std::sqrt(relative_squared));
  return used_up;
}

[[gnu::always_inline]] inline void Simulation::rebuild_in_blocks(Block& b, double next_time) {
  for (double& c : b.slot.moved.shift) c = 0.0;
  rebuild_count(b.slot, b.first, b.last);
  step_barrier_.wait();
  const auto block = static_cast<std::size_t>(b.tid);
  cells_.sum_cells(bin_blocks_, block);
  if (b.tid == 0) rebuild_begin();
  step_barrier_.wait();
  cells_.start_cells(bin_blocks_, block, bin_start_);
  step_barrier_.wait();
  rebuild_bin(b.slot, b.first, b.last);
  step_barrier_.wait();
  if (sorted_) {
    if (b.tid == 0) rebuild_sort();
    step_barrier_.wait();
  }
  rebuild_rows(b.slot, b.first, b.last);
  step_barrier_.wait();
  list_.count_rows(block_rows_, block);
  step_barrier_.wait();
  list_.offset_rows(block_rows_, block);
  if (b.tid == 0) rebuild_size();
  step_barrier_.wait();
  rebuild_place(b.slot, b.first, b.last, next_time);
  step_barrier_.wait();
  if (has_history_) {
    // A row's lower entries were placed by the blocks of their partners.
    rebuild_carry(b.first, b.last);
    step_barrier_.wait();
  }
  if (b.tid == 0) rebuild_end(next_time);
  step_barrier_.wait();
  b.reach = list_reach(0.0);  // the spheres stand where the list was built
  b.lap(b.slot.timing.phases.neighbor);
}

template <class Law>
[[gnu::always_inline]] inline void Simulation::last_forces(LawTables<Law>& laws, Block& b, const StepPlan& plan) {
  pair_phase(laws, b.first, b.last, b.slot, b.slot.overlaps, true);
  b.lap(b.slot.timing.phases.pairs);
  place_planes(plan.time_of(plan.steps), b.first, b.last, b.slot.planes_at);
  wall_phase(laws, b.slot.planes_at, b.first, b.last, b.slot.overlaps, force_view());
  b.lap(b.slot.timing.phases.walls);
  if (plan.verlet) {
    step_barrier_.wait();
    integrate::kick(p_, 0.5 * plan.dt, 0.5 * plan.dt, settings_.gravity, b.first, b.last);
  }
}

[[gnu::always_inline]] inline void Simulation::end_steps(const StepPlan& plan) {
  for (const auto& slot : slots_) overlaps_.merge(slot.overlaps);
  split_ = slots_[0].split;
  std::copy(std::begin(slots_[0].moved.shift), std::end(slots_[0].moved.shift), list_shift_);
  const StepTiming& timing = slots_[0].timing;
  // The fused pass on unsampled steps, shared out as on the sampled ones (the chunks'
  // pair-share sums count as pair contacts).
  const double sampled = timing.sampled.walls + timing.sampled.integration + timing.sampled.pairs;
  auto share_of = [&](double part) { return sampled > 0.0 ? part / sampled : 0.0; };
  const double integration_share = sampled > 0.0 ? share_of(timing.sampled.integration) : 1.0;
  timers_.integration += timing.phases.integration + timing.sampled.integration + integration_share * timing.unsplit;
  timers_.walls += timing.phases.walls + timing.sampled.walls + share_of(timing.sampled.walls) * timing.unsplit;
  timers_.pairs += timing.phases.pairs + timing.sampled.pairs + share_of(timing.sampled.pairs) * timing.unsplit;
  timers_.neighbor += timing.phases.neighbor;
  step_ += plan.steps;
  if (!plan.verlet) thesis_started_ = true;
}

// The kernels, called for one law type on a range of particles.
template <class Law>
void Simulation::pair_phase(LawTables<Law>& laws, std::size_t first, std::size_t last, ThreadSlot& slot,
                            contact::OverlapStats& stats, bool accumulate, bool shares_only,
                            const contact::ListReach& reach) {
  if constexpr (!Law::has_history) {
    if (shares_only) {
      contact::pair_shares_once(laws.pair.data(), particle_material_count_, law_view(), box_, list_,
                                settings_.timestep, first, last, pair_shares_.data(), slot.pairs, stats, reach);
      return;
    }
  }
  if constexpr (Law::has_history) {
    contact::pair_forces(laws.pair.data(), particle_material_count_, law_view(), box_, list_, laws.pair_history.data(),
                         settings_.timestep, first, last, slot.touching, force_view(), stats, accumulate);
  } else {
    contact::pair_forces_once(laws.pair.data(), particle_material_count_, law_view(), box_, list_,
                              settings_.timestep, first, last, pair_shares_.data(), slot.pairs, force_view(), stats,
                              accumulate, reach);
  }
}

template <class Law>
void Simulation::wall_phase(LawTables<Law>& laws, const std::vector<boundary::PlaneAt>& at,
                            std::size_t first, std::size_t last, contact::OverlapStats& stats,
                            const contact::ForceView& out) {
  typename Law::State* history = nullptr;
  if constexpr (Law::has_history) history = laws.wall_history.data();
  boundary::wall_forces(laws.wall.data(), particle_material_count_, wall_material_count_,
                        planes_.data(), at.data(), planes_.size(), law_view(), history, p_.size(),
                        settings_.timestep, first, last, out, stats);
}

void Simulation::place_planes(double t, std::size_t first, std::size_t last,
                              std::vector<boundary::PlaneAt>& at) const {
  at.resize(planes_.size());
  for (std::size_t w = 0; w < planes_.size(); ++w) {
    at[w] = boundary::plane_at(planes_[w], t);
    if (w < dense_springs_.size() && dense_springs_[w]) {
      at[w].dense_springs = true;
    } else if (plane_candidates_.tracked(w)) {
      const auto& c = plane_candidates_.of(w);
      at[w] = boundary::restricted({at[w].origin, at[w].velocity, c.data(), c.data() + c.size()}, first, last);
    }
  }
}

}  // namespace shakebox::sim
