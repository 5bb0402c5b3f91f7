// A run's time against its step count when the time step changes along the run (the
// shaking slowed down: longer collisions, a longer step). The run is a list of pieces,
// each with its own step from its first step on; a piece's start time is where the
// piece before it left the clock, counted as Simulation::time() counts, so the clock and
// the simulation agree to the bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace shakebox::sim {

struct ClockPiece {
  std::int64_t first_step = 0;
  double start_time = 0.0;  // [s] at first_step
  double timestep = 0.0;    // [s]
};

// The piece a step is in: the last one starting at or before it, the first for any step
// before that; and the step's time [s]. pieces: non-empty, in order of first_step.
[[nodiscard]] inline const ClockPiece& piece_of(const std::vector<ClockPiece>& pieces, std::int64_t step) noexcept {
  for (std::size_t k = pieces.size(); k-- > 1;) {
    if (step >= pieces[k].first_step) return pieces[k];
  }
  return pieces.front();
}
[[nodiscard]] inline double time_of(const std::vector<ClockPiece>& pieces, std::int64_t step) noexcept {
  const ClockPiece& p = piece_of(pieces, step);
  return p.start_time + static_cast<double>(step - p.first_step) * p.timestep;
}

class StepClock {
 public:
  // The first piece starts at step 0 and time 0; then one per change of step, at the
  // given times [s], each rounded to the nearest step of the piece before it.
  struct Change {
    double time = 0.0;      // [s]
    double timestep = 0.0;  // [s] from then on
  };
  StepClock(double first_timestep, const std::vector<Change>& changes) {
    if (!(first_timestep > 0.0)) throw std::invalid_argument("a step clock needs a positive time step");
    pieces_.push_back({0, 0.0, first_timestep});
    for (const Change& c : changes) {
      const ClockPiece& last = pieces_.back();
      if (!(c.timestep > 0.0)) throw std::invalid_argument("a step clock needs positive time steps");
      if (c.timestep == last.timestep) continue;
      const std::int64_t step = step_at(c.time);
      if (step <= last.first_step) {
        pieces_.back().timestep = c.timestep;  // a change within the first step of a piece replaces it
        continue;
      }
      pieces_.push_back({step, time_at(step), c.timestep});
    }
  }

  [[nodiscard]] const std::vector<ClockPiece>& pieces() const noexcept { return pieces_; }

  [[nodiscard]] const ClockPiece& piece_at(std::int64_t step) const noexcept { return piece_of(pieces_, step); }
  [[nodiscard]] double time_at(std::int64_t step) const noexcept { return time_of(pieces_, step); }

  // The step nearest to time t [s].
  [[nodiscard]] std::int64_t step_at(double t) const noexcept {
    const ClockPiece* p = &pieces_.front();
    for (const ClockPiece& q : pieces_) {
      if (q.start_time <= t) p = &q;
    }
    return p->first_step + static_cast<std::int64_t>(std::llround((t - p->start_time) / p->timestep));
  }

  // The first step of the next piece after `step`, or the largest step when none follows.
  [[nodiscard]] std::int64_t next_change_after(std::int64_t step) const noexcept {
    for (const ClockPiece& p : pieces_) {
      if (p.first_step > step) return p.first_step;
    }
    return std::numeric_limits<std::int64_t>::max();
  }

 private:
  std::vector<ClockPiece> pieces_;
};

}  // namespace shakebox::sim
