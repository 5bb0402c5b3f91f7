// Storage for one per-particle quantity. Large arrays come from mmap, page-aligned, so
// the i-th elements of all of them share their address bits below 4 KiB and fall into
// the same set of the L1 and L2 caches: the update pass streams some 40 arrays at once,
// more than those caches have ways, and at 64000 spheres and more each array's lines
// evicted the others' (256000 spheres ran at 2.1 times the cost per particle-step of
// 4000). Each array starts at its own cache-line offset within 4 KiB instead.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace shakebox::core {

namespace detail {
inline constexpr std::size_t kLine = 64;      // [bytes] cache line
inline constexpr std::size_t kSetSpan = 4096; // [bytes] address range of the L1's sets
// Successive allocations step through the 64 line offsets of 4 KiB.
inline std::size_t next_stagger() noexcept {
  static std::atomic<std::size_t> count{0};
  return (count.fetch_add(1, std::memory_order_relaxed) % (kSetSpan / kLine)) * kLine;
}
}  // namespace detail

template <class T>
struct StaggeredAllocator {
  using value_type = T;
  StaggeredAllocator() noexcept = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>&) noexcept {}

  // The elements start at the next offset (mod 4 KiB) of the stagger, wherever the
  // block itself came from: malloc serves large blocks from mmap (page-aligned) or,
  // once one has been freed, from the heap (any alignment). The word before the
  // elements says how far back the block starts.
  T* allocate(std::size_t n) {
    auto* base = static_cast<std::byte*>(::operator new(n * sizeof(T) + detail::kSetSpan + detail::kLine));
    const auto at = reinterpret_cast<std::uintptr_t>(base) + sizeof(std::size_t);
    const std::size_t lead = sizeof(std::size_t) + (detail::next_stagger() - at) % detail::kSetSpan;
    std::byte* data = base + lead;
    reinterpret_cast<std::size_t*>(data)[-1] = lead;
    return reinterpret_cast<T*>(data);
  }
  void deallocate(T* p, std::size_t) noexcept {
    auto* data = reinterpret_cast<std::byte*>(p);
    ::operator delete(data - reinterpret_cast<std::size_t*>(data)[-1]);
  }
  template <class U>
  bool operator==(const StaggeredAllocator<U>&) const noexcept { return true; }
};

// A per-particle array, walked in order by the kernels.
template <class T>
using ParticleArray = std::vector<T, StaggeredAllocator<T>>;

}  // namespace shakebox::core
