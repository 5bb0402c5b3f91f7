#include "shakebox/contact/pair_kernel.hpp"

#include <algorithm>

namespace shakebox::contact {

namespace {

// Whether spheres a and b overlap. Explicit fused multiply-adds: the compiler cannot
// contract this differently where it is inlined, so every loop below decides a pair
// alike, as thread-count independence needs. Minimum images only along periodic axes
// (one loop per combination): the corrections along closed ones were a third of the
// arithmetic.
template <bool kX, bool kY, bool kZ>
inline bool overlapping(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                        const double* __restrict radius, std::uint32_t a, std::uint32_t b, const double* len,
                        const double* inv) noexcept {
  double dx = x[a] - x[b], dy = y[a] - y[b], dz = z[a] - z[b];
  if constexpr (kX) dx = std::fma(-len[0], std::nearbyint(dx * inv[0]), dx);
  if constexpr (kY) dy = std::fma(-len[1], std::nearbyint(dy * inv[1]), dy);
  if constexpr (kZ) dz = std::fma(-len[2], std::nearbyint(dz * inv[2]), dz);
  const double range = radius[a] + radius[b];
  return std::fma(dz, dz, std::fma(dy, dy, dx * dx)) < range * range;
}

struct Inverse {
  double len[3], inv[3];
  explicit Inverse(const core::Box& box) noexcept {
    for (int a = 0; a < 3; ++a) {
      len[a] = box.length[static_cast<std::size_t>(a)];
      inv[a] = 1.0 / len[a];
    }
  }
};

// The upper entries' test over positions at(0), ..., at(count - 1), ascending: every
// entry of a range, or those select_near kept; one loop for both.
template <class At>
std::size_t upper_touching_at(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                              const double* __restrict radius, const neighbor::VerletList& list,
                              const core::Box& box, std::size_t u0, At at, std::size_t count,
                              std::uint8_t* __restrict flags, std::uint32_t* __restrict touching) noexcept {
  const Inverse b(box);
  const std::uint32_t* __restrict owner = list.upper().owner.data();
  const std::uint32_t* __restrict neighbor = list.upper().neighbor.data();
  return core::with_periodic_axes(box, [&]<bool kX, bool kY, bool kZ>() {
    std::size_t found = 0;
    for (std::size_t c = 0; c < count; ++c) {
      const std::uint32_t u = at(c);
      const bool t = overlapping<kX, kY, kZ>(x, y, z, radius, owner[u], neighbor[u], b.len, b.inv);
      flags[u - u0] = t ? 1 : 0;
      touching[found] = u;
      found += t ? 1 : 0;
    }
    return found;
  });
}

// The same for lower entries of rows [first, last).
template <class At>
std::size_t lower_touching_at(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                              const double* __restrict radius, const neighbor::VerletList& list,
                              const core::Box& box, std::size_t first, std::size_t last, At at, std::size_t count,
                              const std::uint8_t* __restrict flags, std::size_t u0,
                              std::uint32_t* __restrict touching) noexcept {
  const Inverse b(box);
  const std::uint32_t* __restrict owner = list.lower().owner.data();
  const std::uint32_t* __restrict neighbor = list.lower().neighbor.data();
  const std::uint32_t* __restrict upper = list.lower().other.data();
  return core::with_periodic_axes(box, [&]<bool kX, bool kY, bool kZ>() {
    std::size_t found = 0;
    for (std::size_t c = 0; c < count; ++c) {
      const std::uint32_t l = at(c);
      const std::uint32_t j = neighbor[l];
      // The upper entry of a partner in the block was just tested; one outside it is
      // another thread's, and tested here the same way, as the pair (j, i).
      const bool t = j >= first && j < last
                         ? flags[upper[l] - u0] != 0
                         : overlapping<kX, kY, kZ>(x, y, z, radius, j, owner[l], b.len, b.inv);
      touching[found] = l;
      found += t ? 1 : 0;
    }
    return found;
  });
}

}  // namespace

std::size_t touching_entries(const double* __restrict x, const double* __restrict y,
                             const double* __restrict z, const double* __restrict radius,
                             const std::uint32_t* __restrict owner,
                             const std::uint32_t* __restrict neighbor, const core::Box& box,
                             std::size_t first, std::size_t last,
                             std::uint32_t* __restrict touching) noexcept {
  const Inverse b(box);
  return core::with_periodic_axes(box, [&]<bool kX, bool kY, bool kZ>() {
    std::size_t count = 0;
    for (std::size_t e = first; e < last; ++e) {
      touching[count] = static_cast<std::uint32_t>(e);
      count += overlapping<kX, kY, kZ>(x, y, z, radius, owner[e], neighbor[e], b.len, b.inv) ? 1 : 0;
    }
    return count;
  });
}

std::size_t touching_upper(const double* __restrict x, const double* __restrict y,
                           const double* __restrict z, const double* __restrict radius,
                           const neighbor::VerletList& list, const core::Box& box, std::size_t u0,
                           std::size_t u1, std::uint8_t* __restrict flags,
                           std::uint32_t* __restrict touching) noexcept {
  const auto at = [u0](std::size_t c) { return static_cast<std::uint32_t>(u0 + c); };
  return upper_touching_at(x, y, z, radius, list, box, u0, at, u1 - u0, flags, touching);
}

std::size_t touching_upper_near(const double* __restrict x, const double* __restrict y,
                                const double* __restrict z, const double* __restrict radius,
                                const neighbor::VerletList& list, const core::Box& box, std::size_t u0,
                                const std::uint32_t* __restrict near, std::size_t count,
                                std::uint8_t* __restrict flags, std::uint32_t* __restrict touching) noexcept {
  const auto at = [near](std::size_t c) { return near[c]; };
  return upper_touching_at(x, y, z, radius, list, box, u0, at, count, flags, touching);
}

std::size_t touching_lower(const double* __restrict x, const double* __restrict y,
                           const double* __restrict z, const double* __restrict radius,
                           const neighbor::VerletList& list, const core::Box& box, std::size_t first,
                           std::size_t last, std::size_t l0, std::size_t l1,
                           const std::uint8_t* __restrict flags, std::size_t u0,
                           std::uint32_t* __restrict touching) noexcept {
  const auto at = [l0](std::size_t c) { return static_cast<std::uint32_t>(l0 + c); };
  return lower_touching_at(x, y, z, radius, list, box, first, last, at, l1 - l0, flags, u0, touching);
}

std::size_t touching_lower_near(const double* __restrict x, const double* __restrict y,
                                const double* __restrict z, const double* __restrict radius,
                                const neighbor::VerletList& list, const core::Box& box, std::size_t first,
                                std::size_t last, const std::uint32_t* __restrict near, std::size_t count,
                                const std::uint8_t* __restrict flags, std::size_t u0,
                                std::uint32_t* __restrict touching) noexcept {
  const auto at = [near](std::size_t c) { return near[c]; };
  return lower_touching_at(x, y, z, radius, list, box, first, last, at, count, flags, u0, touching);
}

void select_near(const neighbor::VerletList& list, std::size_t first, std::size_t last, double threshold,
                 std::int64_t build, PairScratch& scratch) {
  const std::size_t u0 = list.upper_begin(first), u1 = list.upper_begin(last);
  const std::size_t l0 = list.lower_begin(first), l1 = list.lower_begin(last);
  if (scratch.near.size() < u1 - u0) scratch.near.resize(u1 - u0);
  if (scratch.near_lower.size() < l1 - l0) scratch.near_lower.resize(l1 - l0);
  std::fill(scratch.upper_flags.begin(), scratch.upper_flags.begin() + static_cast<std::ptrdiff_t>(u1 - u0), 0);
  const float* __restrict gap = list.upper_gaps();
  const std::uint32_t* __restrict mirror_upper = list.lower().other.data();
  // Branch-free appends: which entries qualify is not predictable.
  auto select = [threshold](std::size_t begin, std::size_t end, auto gap_of, std::uint32_t* __restrict near) {
    std::size_t count = 0;
    for (std::size_t e = begin; e < end; ++e) {
      near[count] = static_cast<std::uint32_t>(e);
      count += static_cast<double>(gap_of(e)) <= threshold ? 1 : 0;
    }
    return count;
  };
  scratch.near_count = select(u0, u1, [&](std::size_t u) { return gap[u]; }, scratch.near.data());
  scratch.near_lower_count = select(l0, l1, [&](std::size_t l) { return gap[mirror_upper[l]]; },
                                    scratch.near_lower.data());
  scratch.near_first = first;
  scratch.near_last = last;
  scratch.near_threshold = threshold;
  scratch.near_build = build;
}

void add_pair_shares(const neighbor::VerletList& list, const PairShare* shares, const PairScratch& scratch,
                     std::size_t first, std::size_t last, const ForceView& out) noexcept {
  // Touching entries are listed in row order, so the range's are one run of each list.
  auto add = [&](const neighbor::ListHalf& half, const std::uint32_t* touching, std::size_t count,
                 std::size_t p0, std::size_t p1) {
    const std::uint32_t* begin = std::lower_bound(touching, touching + count, p0);
    const std::uint32_t* end = std::lower_bound(begin, touching + count, p1);
    for (const std::uint32_t* at = begin; at != end; ++at) {
      const PairShare& share = shares[half.entry[*at]];
      out.add(half.owner[*at], share.force, share.torque);
    }
  };
  add(list.upper(), scratch.upper_touching.data(), scratch.upper_count, list.upper_begin(first),
      list.upper_begin(last));
  add(list.lower(), scratch.lower_touching.data(), scratch.lower_count, list.lower_begin(first),
      list.lower_begin(last));
}

}  // namespace shakebox::contact
