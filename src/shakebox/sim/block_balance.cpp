#include "shakebox/sim/block_balance.hpp"

#include <algorithm>
#include <cmath>

namespace shakebox::sim {

void even_blocks(std::span<std::size_t> split, std::size_t n) noexcept {
  const std::size_t team = split.size() - 1;
  for (std::size_t t = 0; t <= team; ++t) split[t] = n * t / team;
}

void rebalance(std::span<std::size_t> split, std::span<const double> busy) noexcept {
  const std::size_t team = split.size() - 1;
  const std::size_t n = split[team];
  // The smallest block, a quarter share on the alignment; too few particles to move.
  const std::size_t smallest = team < 2 ? 0 : n / (4 * team) / kBlockAlign * kBlockAlign;
  if (smallest == 0) return;
  double speed_sum = 0.0;  // particles per second, all threads
  for (std::size_t t = 0; t < team; ++t) {
    const double size = static_cast<double>(split[t + 1] - split[t]);
    if (!(busy[t] > 0.0) || !(size > 0.0)) return;
    speed_sum += size / busy[t];
  }
  std::size_t old_start = split[0];
  for (std::size_t t = 0; t + 1 < team; ++t) {
    const std::size_t old_end = split[t + 1];
    const double size = static_cast<double>(old_end - old_start);
    const double target = static_cast<double>(n) * (size / busy[t]) / speed_sum;
    const double end = static_cast<double>(split[t]) + size + 0.5 * (target - size);
    const auto at = static_cast<std::size_t>(std::llround(std::max(0.0, end) / static_cast<double>(kBlockAlign))) * kBlockAlign;
    // split[t] is aligned (0, or set here), so both bounds are, and lo <= hi.
    const std::size_t lo = split[t] + smallest;
    const std::size_t hi = (n - smallest * (team - t - 1)) / kBlockAlign * kBlockAlign;
    split[t + 1] = std::clamp(at, lo, hi);
    old_start = old_end;
  }
}

}  // namespace shakebox::sim
