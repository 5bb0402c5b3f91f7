// A barrier for the threads of one step. OpenMP's barrier costs about 1.6 us on this
// project's two-core VM, and a step of the reference tray has two (four with a list
// build) against ~20-40 us of work; spinning on one shared counter costs 0.3-0.4 us.
// After a while of spinning a thread yields, so that more threads than cores (tests
// run side by side) still make progress.
#pragma once

#include <atomic>
#include <thread>

namespace shakebox::sim {

class SpinBarrier {
 public:
  // Call once, from one thread, before any thread waits (and not while one does).
  void reset(int threads) noexcept {
    threads_ = threads;
    arrived_.store(0, std::memory_order_relaxed);
  }

  // Returns once all threads have called it. Everything a thread wrote before is visible
  // to every thread after: the arrivals form one release sequence the last arrival
  // acquires, and its release of the new generation is acquired by every waiter.
  void wait() noexcept {
    const unsigned generation = generation_.load(std::memory_order_relaxed);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(generation + 1, std::memory_order_release);
      return;
    }
    for (int spin = 0; generation_.load(std::memory_order_acquire) == generation; ++spin) {
      if (spin < kSpins) {
        pause();
      } else {
        std::this_thread::yield();
      }
    }
  }

 private:
  static constexpr int kSpins = 20000;  // some 100 us before yielding
  static void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
  int threads_ = 1;
};

}  // namespace shakebox::sim
