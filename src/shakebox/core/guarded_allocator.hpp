// Storage for a thread's own scratch, written at every step: each block has a guard of
// untouched bytes on both sides. A core's prefetchers run some 2 KiB past the ends of
// what it streams through, so two threads' buffers that meet on the heap would take each
// other's lines at every step (docs/performance.md, "Threads' neighbouring data").
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace shakebox::core {

template <class T>
struct GuardedAllocator {
  using value_type = T;
  static constexpr std::size_t kGuard = 4096;  // [bytes] on each side
  static constexpr std::align_val_t kAlign{64};

  GuardedAllocator() noexcept = default;
  template <class U>
  GuardedAllocator(const GuardedAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    auto* base = static_cast<std::byte*>(::operator new(n * sizeof(T) + 2 * kGuard, kAlign));
    return reinterpret_cast<T*>(base + kGuard);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    ::operator delete(reinterpret_cast<std::byte*>(p) - kGuard, n * sizeof(T) + 2 * kGuard, kAlign);
  }
  template <class U>
  bool operator==(const GuardedAllocator<U>&) const noexcept { return true; }
};

// A vector of a thread's own, away from other threads' data.
template <class T>
using GuardedVector = std::vector<T, GuardedAllocator<T>>;

}  // namespace shakebox::core
