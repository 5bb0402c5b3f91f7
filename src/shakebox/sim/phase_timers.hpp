// Wall-clock totals of the phases of the time step (measured on thread 0), reported in
// summary.json and by `shakebox bench` so that optimisation starts from a measurement.
#pragma once

#include <chrono>

namespace shakebox::sim {

struct PhaseTimers {
  double integration = 0.0;  // kick and drift, with a dense floor's contact (update_pass.hpp) [s]
  double neighbor = 0.0;     // list builds and spatial sorts [s]
  double pairs = 0.0;        // gravity and pair contacts [s]
  double walls = 0.0;        // other particle-wall contacts [s]
  double output = 0.0;       // snapshots, checks, progress, outside the step [s]

  [[nodiscard]] double total() const noexcept { return integration + neighbor + pairs + walls + output; }
};

// Adds the time since construction (or the last lap) to a phase total.
class PhaseClock {
 public:
  PhaseClock() : last_(std::chrono::steady_clock::now()) {}
  void lap(double& total) {
    const auto now = std::chrono::steady_clock::now();
    total += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_;
};

// A thread's time on one pass, read only when `on` (a clock read costs ~30 ns).
class BusyClock {
 public:
  explicit BusyClock(bool on) : on_(on) {
    if (on_) start_ = std::chrono::steady_clock::now();
  }
  void add_to(double& total) const {
    if (on_) total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace shakebox::sim
