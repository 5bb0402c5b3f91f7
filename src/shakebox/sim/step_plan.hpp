// What one call of Simulation::advance shares among its steps and threads (StepPlan), and
// what changes from step to step (StepFlags): the step index, its time, and which of the
// step's optional parts run (timing samples, the blocks' balance, the fused floor).
#pragma once

#include <cstddef>
#include <cstdint>

namespace shakebox::sim {

struct StepFlags {
  std::int64_t s = 0;            // step within the call; 0 moves with the forces already there
  double time = 0.0;             // [s] of step s
  bool sampled = false;          // the fused pass timed chunk by chunk
  bool timed = false;            // the threads' busy times measured for the balance
  bool chunk_forces = false;     // pair shares summed chunk by chunk (laws without history)
  bool floor_in_update = false;  // the dense floor evaluated inside the update pass
  bool balance_now = false;      // the blocks follow the last window's times after this step
};

struct StepPlan {
  // One step in this many is timed chunk by chunk: a clock read costs ~30 ns on this
  // project's VM, and a step has ~16 chunks per thread.
  static constexpr std::int64_t kSplitSample = 8;

  std::int64_t steps = 0;
  std::int64_t step0 = 0;       // the simulation's step when the call began
  std::int64_t start_step = 0;  // the step of start_time
  double start_time = 0.0;      // [s]
  double dt = 0.0;              // [s]
  bool verlet = true;           // velocity Verlet; else the thesis' scheme (eq. 3.26)
  bool thesis_first = false;    // the thesis' scheme starts with this call
  bool has_history = false;
  int threads = 1;
  int balance_every = 0;
  std::ptrdiff_t update_plane = -1;  // the first dense plane facing up, evaluated in the update pass

  [[nodiscard]] double time_of(std::int64_t s) const noexcept {
    return start_time + static_cast<double>(step0 + s - start_step) * dt;
  }

  [[nodiscard]] StepFlags flags(std::int64_t s, bool balancing) const noexcept {
    StepFlags f;
    f.s = s;
    f.time = time_of(s);
    f.sampled = (step0 + s) % kSplitSample == 0;
    f.timed = balancing && f.sampled;
    f.chunk_forces = s > 0 && !has_history;
    f.floor_in_update = s > 0 && update_plane >= 0;
    f.balance_now = balancing && (step0 + s + 1) % balance_every == 0;
    return f;
  }
};

}  // namespace shakebox::sim
