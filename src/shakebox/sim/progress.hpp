// Progress of a long run on a terminal: simulated time, percent, steps per second, ETA.
// Quiet when stderr is not a terminal (logs, CI) or when asked to be.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace shakebox::sim {

class Progress {
 public:
  Progress(std::string label, double end_time, bool quiet);
  // Redraws at most a few times per second.
  void update(double time, std::int64_t steps_done);
  void finish();
  [[nodiscard]] bool active() const noexcept { return active_; }

 private:
  std::string label_;
  double end_time_;
  bool active_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

}  // namespace shakebox::sim
