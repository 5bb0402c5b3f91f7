// What contact::pair_forces_once keeps between its loops: per list entry, and per thread.
#pragma once

#include <cstdint>
#include <limits>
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
  // The block's entries that may touch (select_near): upper and lower positions whose
  // pair's gap at the build is at most near_threshold, ascending; the flags of the other
  // upper entries stay zero. Kept while the list (near_build), the block (near_first,
  // near_last) and the threshold hold.
  core::GuardedVector<std::uint32_t> near, near_lower;
  std::size_t near_count = 0, near_lower_count = 0, near_first = 0, near_last = 0;
  double near_threshold = 0.0;  // [m]
  std::int64_t near_build = -1;  // -1: no selection (the flags were written for every entry)
};

// How far two spheres may have come closer since the list build, for the pair loops'
// selection: reach bounds |d_i - d_j| (DisplacementBounds::relative_squared, its root);
// the selection takes gaps up to reach + slack, so that it lasts while reach grows by
// slack. build: which of the list's builds the bound is for. Infinite reach: every
// entry is tested.
struct ListReach {
  double reach = std::numeric_limits<double>::infinity();  // [m]
  double slack = 0.0;                                        // [m]
  std::int64_t build = -1;
};

}  // namespace shakebox::contact
