#include "shakebox/sim/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace shakebox::sim {

Progress::Progress(std::string label, double end_time, bool quiet)
    : label_(std::move(label)),
      end_time_(end_time),
      active_(!quiet && ::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Progress::update(double time, std::int64_t steps_done) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  drawn_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = end_time_ > 0.0 ? time / end_time_ : 1.0;
  const double rate = elapsed > 0.0 ? static_cast<double>(steps_done) / elapsed : 0.0;
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r%s t = %.3f / %.3f s  %5.1f %%  %.3g steps/s  ETA %02d:%02d:%02d   ",
               label_.c_str(), time, end_time_, 100.0 * fraction, rate, static_cast<int>(eta) / 3600,
               static_cast<int>(eta) / 60 % 60, static_cast<int>(eta) % 60);
  std::fflush(stderr);
}

void Progress::finish() {
  if (active_ && drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace shakebox::sim
