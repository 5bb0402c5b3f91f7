// What contact::pair_forces_once keeps between its loops: per list entry, and per thread.
#pragma once

#include <cstdint>
#include <vector>

#include "shakebox/core/guarded_allocator.hpp"
#include "shakebox/core/vec3.hpp"

namespace shakebox::contact {

// One sphere's share of a pair contact.
struct PairShare {
  core::Vec3 force;   // [N]
  core::Vec3 torque;  // [N m]
};

// pair_forces_once's scratch: per thread, grown only when the list grows.
struct PairScratch {
  static constexpr std::uint32_t kNone = 0xffffffffu;
  struct Evaluated {
    std::uint32_t upper;    // the pair's upper entry, as a position among the upper ones
    std::uint32_t share_i;  // where the upper sphere's share goes, or kNone
    std::uint32_t share_j;  // where the lower sphere's share goes, or kNone
  };
  core::GuardedVector<std::uint32_t> upper_touching, lower_touching;
  std::size_t upper_count = 0, lower_count = 0;  // how many of each the last pass found
  // Whether each of the block's upper entries touches, [u - the block's first]. The
  // thread's own, not one array for all: the lines of a shared array where two
  // threads' slots meet moved between the cores every step (a core's prefetcher runs
  // some 2 KiB past the end of what it writes), which cost 5 % of a step at 4000 spheres
  // on two threads.
  core::GuardedVector<std::uint8_t> upper_flags;
  core::GuardedVector<Evaluated> evaluated;
};

}  // namespace shakebox::contact
