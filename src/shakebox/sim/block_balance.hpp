// The threads' blocks of particles, moved so that each thread's passes take as long as
// the others'. Equal blocks need not be equal work: stripes hold more contacts than the
// gas between them, and the vCPUs of a shared machine run at different speeds (on this
// project's VM one ran 20 % slower than the other for minutes). Every pass gives the same
// bits for any split into blocks (tests/sim/determinism_test.cpp), so the split may
// follow measured times.
#pragma once

#include <cstddef>
#include <span>

namespace shakebox::sim {

// Boundaries split[0] = 0 < split[1] < ... < split[team] = n of equal blocks.
void even_blocks(std::span<std::size_t> split, std::size_t n) noexcept;

// Moves the inner boundaries halfway towards blocks that would each take the same time,
// from busy[t], the time [s] thread t spent on its block split[t] .. split[t+1].
// Inner boundaries move to multiples of kBlockAlign (no cache line of doubles shared by
// two threads' writes) and no block shrinks below a quarter of an equal share, whatever
// the noise in the times. Without a positive time for every thread, or with fewer than
// 4 kBlockAlign particles per thread, nothing moves.
void rebalance(std::span<std::size_t> split, std::span<const double> busy) noexcept;

inline constexpr std::size_t kBlockAlign = 8;

}  // namespace shakebox::sim
