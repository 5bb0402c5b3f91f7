// The soft-sphere MD of thesis 3.5.1: Simulation::advance runs the time step (sim/step.cpp),
// whose body reads top to bottom: pair contacts; wall contacts, kick and drift, fused
// over small chunks of particles (all three need only the particle itself); the blocks'
// balance; a list rebuild (sim/list_rebuild.cpp) if the skin is used up. Threads share the
// particles in blocks inside one parallel region, the list build included; each phase has a timer.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shakebox/boundary/plane.hpp"
#include "shakebox/boundary/plane_candidates.hpp"
#include "shakebox/boundary/wall_kernel.hpp"
#include "shakebox/contact/kinematics_view.hpp"
#include "shakebox/contact/pair_scratch.hpp"
#include "shakebox/core/box.hpp"
#include "shakebox/core/particles.hpp"
#include "shakebox/core/snapshot.hpp"
#include "shakebox/integrate/scheme.hpp"
#include "shakebox/neighbor/link_cells.hpp"
#include "shakebox/neighbor/verlet_list.hpp"
#include "shakebox/sim/law_tables.hpp"
#include "shakebox/sim/phase_timers.hpp"
#include "shakebox/sim/simulation_state.hpp"
#include "shakebox/sim/spin_barrier.hpp"
#include "shakebox/sim/step_plan.hpp"
#include "shakebox/sim/step_traffic.hpp"

namespace shakebox::sim {

struct Settings {
  double timestep = 8e-6;                   // [s]
  core::Vec3 gravity{0.0, 0.0, -10.0};      // [m/s^2]
  integrate::Scheme scheme = integrate::Scheme::VelocityVerlet;
  bool confine_to_floor = false;            // eq. 3.28
  double skin = 2.5e-4;                     // Verlet skin [m]
  int sort_every = 20;                      // spatial sort every n-th list build (0: never)
  double max_overlap_fraction = 0.2;        // stop when an overlap exceeds this share of R
  int threads = 1;
  // With several threads the blocks follow the threads' measured times every this many
  // steps (sim/block_balance.hpp; 0: equal blocks). Results do not depend on it.
  int balance_every = 64;
};

enum class Health { Ok, OverlapTooLarge, LeftBox, NotFinite };

struct Energies {
  double kinetic = 0.0;     // translational, sum m v^2 / 2 [J]
  double rotational = 0.0;  // sum I w^2 / 2 [J]
  double potential = 0.0;   // -sum m g . r [J]
};

// Why a saved state's contact history cannot continue under these contacts: the states
// of another law, or entries of another size (a checkpoint of another shakebox version);
// "" when it can.
[[nodiscard]] std::string history_mismatch(const SimulationState& state, const ContactSetup& contacts);

class Simulation {
 public:
  Simulation(core::Particles particles, const core::Box& box, std::vector<boundary::Plane> planes,
             const ContactSetup& contacts, const Settings& settings, double start_time = 0.0,
             std::int64_t start_step = 0);

  // Continues from a saved state (a checkpoint) with the same box, walls, laws, settings.
  Simulation(SimulationState state, const core::Box& box, std::vector<boundary::Plane> planes,
             const ContactSetup& contacts, const Settings& settings);
  [[nodiscard]] SimulationState state() const;

  // Advances by `steps` time steps; returns the health of the state afterwards. Velocities
  // are synchronous with positions on return.
  Health advance(std::int64_t steps);
  // Steps from now on take dt [s] (sim/step_clock.hpp): time() goes on from where it is.
  // Between two calls of advance velocities are synchronous with positions, so the
  // velocity-Verlet steps on either side need nothing else.
  void change_timestep(double dt);

  [[nodiscard]] double time() const noexcept { return start_time_ + static_cast<double>(step_ - start_step_) * settings_.timestep; }
  [[nodiscard]] std::int64_t step() const noexcept { return step_; }
  [[nodiscard]] const core::Particles& particles() const noexcept { return p_; }
  [[nodiscard]] const core::Box& box() const noexcept { return box_; }
  [[nodiscard]] const Settings& settings() const noexcept { return settings_; }
  [[nodiscard]] const std::vector<boundary::Plane>& planes() const noexcept { return planes_; }
  [[nodiscard]] const PhaseTimers& timers() const noexcept { return timers_; }
  [[nodiscard]] const contact::OverlapStats& overlaps() const noexcept { return overlaps_; }
  [[nodiscard]] const std::string& health_message() const noexcept { return health_message_; }
  [[nodiscard]] std::int64_t list_builds() const noexcept { return list_builds_; }
  [[nodiscard]] std::size_t list_entries() const noexcept { return list_.entries(); }
  // What the bytes a step moves follow from (sim/step_traffic.hpp), counted in the present
  // state: list pairs, pairs in contact, side-wall candidates; steps_per_build is left
  // for the caller, who measured it.
  [[nodiscard]] StepShape step_shape() const;
  // The threads' blocks of particles as the last advance left them: boundaries from 0 to
  // the particle count (empty before the first).
  [[nodiscard]] const std::vector<std::size_t>& blocks() const noexcept { return split_; }
  // Per plane: whether the dense loop takes its contact springs until the next list build
  // (boundary::PlaneAt::dense_springs; laws with history only).
  [[nodiscard]] const std::vector<bool>& dense_spring_planes() const noexcept { return dense_springs_; }

  [[nodiscard]] Energies energies() const;
  // The state in id order, with the tray displacement of plane `tray_plane` (if any).
  [[nodiscard]] core::Snapshot snapshot(int tray_plane = 0) const;

 private:
  // The members a SimulationState holds one for one, each with its field: state() copies
  // them out and the restoring constructor moves them in, so neither can miss one.
  template <class Self, class State, class F>
  static void each_saved(Self& sim, State& st, F&& f);
  // Particles per chunk of the fused wall-kick-drift pass: its ~25 arrays (50 KB) stay
  // in the core's nearest caches between the wall loop and the update.
  static constexpr std::size_t kFusedChunk = 256;
  // Thread 0's phase times in one call of run_steps.
  struct StepTiming {
    PhaseTimers phases;
    PhaseTimers sampled;   // walls, integration and chunk pair sums, steps timed chunk by chunk [s]
    double unsplit = 0.0;  // the fused pass on the other steps [s]
  };
  // Per-thread scratch on its own cache lines, so threads never share a written line;
  // kept between calls so that no step allocates.
  struct alignas(64) ThreadSlot {
    neighbor::DisplacementBounds moved;
    contact::OverlapStats overlaps;
    std::vector<std::uint32_t> touching;  // pair kernel scratch (laws with history)
    contact::PairScratch pairs;           // pair kernel scratch (laws without)
    neighbor::BinBlock bin;               // this block's share of a list build's binning
    neighbor::VerletRows rows;            // this block's rows of a list build
    boundary::CandidateBlock candidates;  // this block's plane candidates of a list build
    std::vector<std::size_t> plane_touching;  // per plane: this block's spheres touching it at a list build
    std::vector<boundary::PlaneAt> planes_at, chunk_planes_at;  // this step's planes, for the block and a chunk
    std::vector<std::size_t> split;  // this thread's copy of the blocks' boundaries
    std::vector<double> busy_of;     // every thread's busy_published, read after a window
    double busy = 0.0;               // [s] this window's pair and update passes, sampled steps
    double busy_published = 0.0;     // [s] the last window's
    StepTiming timing;
    // A chunk's forces and torques (six arrays of kFusedChunk): summed from the pairs'
    // shares and the side walls just before its update pass, which reads them from the
    // core's nearest cache; the particles' own arrays would be written and read back
    // from memory every step (a quarter of the update pass's traffic). Zero between
    // chunks: the update pass clears what it used.
    core::GuardedVector<double> chunk_forces;
    contact::ForceView chunk_force_view(std::size_t c0) {
      chunk_forces.resize(6 * kFusedChunk, 0.0);
      double* f = chunk_forces.data();
      return {f, f + kFusedChunk, f + 2 * kFusedChunk, f + 3 * kFusedChunk, f + 4 * kFusedChunk,
              f + 5 * kFusedChunk, c0};
    }
  };

  // A thread's block of particles within one call of run_steps.
  struct Block {
    int tid;
    int team;
    ThreadSlot& slot;
    std::size_t first, last;  // the block's particles [first, last)
    bool balancing;           // the blocks follow the threads' measured times
    PhaseClock clock;
    contact::ListReach reach;  // for the next pair pass: how far spheres came closer since the build
    void lap(double& total) { if (tid == 0) clock.lap(total); }  // thread 0's phase timers
  };

  // The step (sim/step.cpp), its phases in the order they run.
  template <class Law>
  void run_steps(LawTables<Law>& laws, std::int64_t steps);
  template <class Law>
  void first_forces(LawTables<Law>& laws);
  StepPlan plan_steps(std::int64_t steps, bool has_history);
  Block begin_block(const StepPlan& plan);
  template <class Law>
  void pair_pass(LawTables<Law>& laws, Block& b, const StepFlags& f);
  template <class Law>
  void chunk_pass(LawTables<Law>& laws, Block& b, const StepPlan& plan, const StepFlags& f);
  void balance_blocks(Block& b, const StepFlags& f);
  // next_time: when the positions the step has just reached are next evaluated [s].
  [[nodiscard]] bool list_used_up(Block& b, double next_time);
  // The pair pass's reach [m] for the present list, with a sixteenth of the skin beyond
  // it: the selection lasts while the reach grows by that much, some 16 in a list's life.
  [[nodiscard]] contact::ListReach list_reach(double reach) const noexcept {
    return {reach, settings_.skin / 16.0, list_builds_};
  }
  void rebuild_in_blocks(Block& b, double next_time);
  template <class Law>
  void last_forces(LawTables<Law>& laws, Block& b, const StepPlan& plan);
  void end_steps(const StepPlan& plan);

  // shares_only (laws without history): the pairs' shares, summed later chunk by chunk.
  template <class Law>
  void pair_phase(LawTables<Law>& laws, std::size_t first, std::size_t last, ThreadSlot& slot,
                  contact::OverlapStats& stats, bool accumulate = false, bool shares_only = false,
                  const contact::ListReach& reach = {});
  template <class Law>
  void wall_phase(LawTables<Law>& laws, const std::vector<boundary::PlaneAt>& at,
                  std::size_t first, std::size_t last, contact::OverlapStats& stats,
                  const contact::ForceView& out);
  // The planes at time t and their candidates among particles [first, last).
  void place_planes(double t, std::size_t first, std::size_t last, std::vector<boundary::PlaneAt>& at) const;
  void track_planes(double list_time);
  void mark_tracked_planes();
  // Spheres of [first, last) touching plane w where the list is built, and from their
  // count over all spheres whether the plane's springs go to the dense loop until the
  // next build (boundary::may_take_dense_springs: a quarter or more touching).
  [[nodiscard]] std::size_t touching_at_build(std::size_t w, std::size_t first, std::size_t last,
                                              double list_time) const noexcept;
  [[nodiscard]] bool dense_springs_for(std::size_t w, std::size_t touching) const noexcept;
  // The list build in the parts of LinkCells' binning and VerletList's: count, the cells'
  // sums and starts, bin, rows, their counts and offsets, place and carry on every thread
  // for its block; begin (beside the sums), sort (every sort_every-th build), size
  // (beside the offsets) and end on one thread. Each part starts once all blocks are done
  // with the part before.
  void rebuild_list();
  void use_blocks(int team);  // the first team slots' parts, in block order, for a build
  void rebuild_count(ThreadSlot& slot, std::size_t first, std::size_t last);
  void rebuild_begin();
  void rebuild_bin(ThreadSlot& slot, std::size_t first, std::size_t last);
  void rebuild_sort();
  void rebuild_rows(ThreadSlot& slot, std::size_t first, std::size_t last);
  void rebuild_size();
  // list_time: when the positions the list is built from are evaluated [s].
  void rebuild_place(ThreadSlot& slot, std::size_t first, std::size_t last, double list_time);
  // Contact springs carried over to the new list, for rows [first, last), once all placed.
  // The rebuild's parts reach the springs through laws_ (visit_history), typed by the law.
  void rebuild_carry(std::size_t first, std::size_t last);
  void rebuild_end(double list_time);
  void select_laws(const ContactSetup& contacts);
  Health check_health();
  [[nodiscard]] contact::KinematicsView law_view() const noexcept;
  [[nodiscard]] contact::ForceView force_view() noexcept;

  core::Particles p_;
  core::Box box_;
  std::vector<boundary::Plane> planes_;
  Settings settings_;
  std::size_t particle_material_count_ = 1;
  std::size_t wall_material_count_ = 1;
  AnyTables laws_;          // the laws and, for a law with history, the contact springs
  bool has_history_ = false;

  neighbor::LinkCells cells_;
  neighbor::VerletList list_;
  std::vector<std::size_t> bin_order_, bin_start_;
  core::ParticleArray<double> permute_scratch_;
  std::vector<std::size_t> sort_order_;  // new index k held old index sort_order_[k]
  bool sorted_ = false;                  // the current build sorted the particles
  neighbor::VerletList old_list_;        // the list before the build (contact history)
  std::vector<ThreadSlot> slots_;
  std::vector<neighbor::BinBlock*> bin_blocks_;    // the blocks' binnings, in block order, for a build
  std::vector<neighbor::VerletRows*> block_rows_;  // the blocks' rows, in block order, for a build
  std::vector<const boundary::CandidateBlock*> candidate_blocks_;  // the blocks' plane candidates, likewise
  std::vector<std::size_t> split_;  // the blocks' boundaries the last call ended with
  SpinBarrier step_barrier_;
  std::vector<bool> tracked_planes_;  // planes visited for their candidates only
  std::vector<bool> dense_springs_;   // planes whose springs the dense loop takes (boundary::PlaneAt)
  boundary::PlaneCandidates plane_candidates_;
  core::ParticleArray<double> x_ref_, y_ref_, z_ref_;
  double list_shift_[3] = {0.0, 0.0, 0.0};  // [m] the rebuild criterion's shift (DisplacementBounds)
  double list_time_ = 0.0;                  // [s] when the list was built
  // One slot per list entry for laws evaluated once per pair (contact::pair_forces_once).
  std::vector<contact::PairShare> pair_shares_;
  core::ParticleArray<double> law_vx_, law_vy_, law_vz_;  // thesis scheme: the laws' velocity
  std::int64_t list_builds_ = 0;

  double start_time_ = 0.0;
  std::int64_t start_step_ = 0;
  std::int64_t step_ = 0;
  bool forces_current_ = false;  // forces belong to the current positions
  bool thesis_started_ = false;
  contact::OverlapStats overlaps_;
  PhaseTimers timers_;
  std::string health_message_;
};

}  // namespace shakebox::sim
